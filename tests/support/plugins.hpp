// A plugin of a built library, loaded by the host's own loader
// (rl::host::Registry, PluginLibrary), and its instances created with the
// parameters `rlhost run` would give them: the schema's defaults with
// overrides, through rl::host::build_params.
//
//   const rl::test::Plugin td("librl_td.so", "q_learning");
//   auto agent = td.agent(obs, act, 7, "alpha = 0.5\nepsilon = 0.0");
//   const rl::host::ParamSet p = td.params("gamma = 2.0");   // throws UsageError
#pragma once

#include <rl/plugin.h>
#include <toml++/toml.h>

#include <cstdint>
#include <memory>
#include <rl/host/handles.hpp>
#include <rl/host/params.hpp>
#include <rl/host/registry.hpp>
#include <string>
#include <string_view>

namespace rl::test {

// A descriptor's defaults with `overrides` (TOML text or a table), checked
// and filled in by host::build_params as a scenario's values are; throws
// host::UsageError for a value the schema refuses.
host::ParamSet params(const rl_plugin_descriptor_t& descriptor, std::string_view overrides = "");
host::ParamSet params(const rl_plugin_descriptor_t& descriptor, const toml::table& overrides);

// RL_PLUGIN_DIR/name for a bare file name ("librl_td.so"), else `name` itself.
std::string plugin_file(const std::string& name);

// The library at plugin_file(file), opened once per test process by the
// host's loader and kept loaded. Throws host::PluginError.
std::shared_ptr<host::PluginLibrary> library(const std::string& file);

class Plugin {
 public:
  // The plugin `id` of the library `file` (see plugin_file). The library is
  // opened once per test process and stays loaded. Throws host::PluginError.
  Plugin(const std::string& file, const std::string& id);

  const host::PluginRef& ref() const { return ref_; }
  const rl_plugin_descriptor_t& descriptor() const { return *ref_.descriptor; }
  const rl_plugin_factory_t* factory() const { return ref_.library->factory(); }
  const char* id() const { return ref_.descriptor->id; }

  // rl::test::params of this plugin's descriptor.
  host::ParamSet params(std::string_view overrides = "") const;
  host::ParamSet params(const toml::table& overrides) const;

  // An instance; throws host::PluginError with the plugin's message when
  // create fails. `host` may be null.
  host::EnvHandle env(std::string_view overrides = "", const rl_host_t* host = nullptr) const;
  host::EnvHandle env(const host::ParamSet& params, const rl_host_t* host = nullptr) const;
  host::AgentHandle agent(const rl_space_t& obs, const rl_space_t& act, uint64_t seed,
                          std::string_view overrides = "", const rl_host_t* host = nullptr) const;
  host::AgentHandle agent(const rl_space_t& obs, const rl_space_t& act, uint64_t seed,
                          const host::ParamSet& params, const rl_host_t* host = nullptr) const;

  // What create returns for these parameters, and the message of a failure.
  struct Created {
    rl_status_t status;
    std::string message;
  };
  Created try_env(const host::ParamSet& params, const rl_host_t* host = nullptr) const;
  Created try_agent(const rl_space_t& obs, const rl_space_t& act, uint64_t seed,
                    const host::ParamSet& params, const rl_host_t* host = nullptr) const;

 private:
  rl_env_t* create_env(const host::ParamSet& params, const rl_host_t* host, Created& c) const;
  rl_agent_t* create_agent(const rl_space_t& obs, const rl_space_t& act, uint64_t seed,
                           const host::ParamSet& params, const rl_host_t* host, Created& c) const;
  host::PluginRef ref_;
};

// An instance's spaces; throw host::PluginError when the call fails.
rl_space_t observation_space(const rl_env_t* env);
rl_space_t action_space(const rl_env_t* env);

}  // namespace rl::test
