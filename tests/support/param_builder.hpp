// Parameters set one by one over a descriptor's defaults, built by the
// host's rl::host::build_params (see rl::test::params) each time they are
// read: a name the schema lacks or a value of the wrong type throws
// host::UsageError, as in a scenario.
//
//   rl::test::ParamBuilder p(descriptor);
//   p.real("gamma", 0.9).ints("policy", {1, 0});
//   Agent agent(p.sdk(), ...);
#pragma once

#include <rl/plugin.h>
#include <toml++/toml.h>

#include <cstdint>
#include <optional>
#include <rl/host/params.hpp>
#include <rl/sdk/params.hpp>
#include <string>
#include <vector>

namespace rl::test {

class ParamBuilder {
 public:
  explicit ParamBuilder(const rl_plugin_descriptor_t& descriptor);
  ParamBuilder(const ParamBuilder& other);
  ParamBuilder& operator=(const ParamBuilder&) = delete;

  ParamBuilder& real(const char* name, double value);
  ParamBuilder& integer(const char* name, int64_t value);
  ParamBuilder& boolean(const char* name, bool value);
  ParamBuilder& string(const char* name, const std::string& value);
  ParamBuilder& ints(const char* name, const std::vector<int64_t>& value);
  // A flat list, or rows of `columns` values.
  ParamBuilder& reals(const char* name, const std::vector<double>& value, size_t columns = 0);

  const rl_params_t* c();
  sdk::Params sdk() { return sdk::Params(c()); }
  const rl_plugin_descriptor_t& descriptor() const { return descriptor_; }

 private:
  const rl_plugin_descriptor_t& descriptor_;
  toml::table overrides_;
  std::optional<host::ParamSet> built_;
};

}  // namespace rl::test
