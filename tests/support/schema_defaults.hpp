// One check per plugin that declares its parameters with rl::sdk::schema:
// the library exports exactly the schema's rows, and the defaults that the
// host reads from the descriptor (what `rlhost describe` shows) give back the
// schema's typed defaults.
#pragma once

#include <catch2/catch.hpp>
#include <cstring>
#include <rl/host/params.hpp>
#include <rl/host/registry.hpp>
#include <rl/sdk.hpp>
#include <string>

namespace rl::test {

template <const auto& Schema>
void check_schema_defaults(const std::string& plugin_id) {
  host::Registry registry({RL_PLUGIN_DIR});
  const rl_plugin_descriptor_t* d = nullptr;
  for (const auto& ref : registry.all())
    if (plugin_id == ref.descriptor->id) d = ref.descriptor;
  REQUIRE(d != nullptr);

  const rl_param_spec_t* rows = sdk::spec_table<Schema>();
  REQUIRE(d->param_count == Schema.size);
  for (size_t i = 0; i < Schema.size; ++i) {
    INFO(plugin_id << " parameter " << i << " (" << rows[i].name << ")");
    const rl_param_spec_t& got = d->params[i];
    CHECK(std::string(got.name) == rows[i].name);
    CHECK(got.type == rows[i].type);
    CHECK(got.flags == rows[i].flags);
    CHECK(got.min == rows[i].min);
    CHECK(got.max == rows[i].max);
    CHECK((got.default_value == nullptr) == (rows[i].default_value == nullptr));
    if (got.default_value && rows[i].default_value)
      CHECK(std::string(got.default_value) == rows[i].default_value);
    CHECK(std::string(got.doc) == rows[i].doc);
  }

  const host::ParamSet defaults = host::build_params(*d, nullptr, "params", "(defaults)");
  const auto read = Schema.read(sdk::Params(defaults.c()), plugin_id);
  CHECK(Schema.equal(read, Schema.defaults()));
}

}  // namespace rl::test
