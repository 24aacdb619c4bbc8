// rl/host/agent_source.hpp — where run_scenario gets its agent from.
//
// The default loads the agent's library into this process through the
// registry (fast, for trusted code). rlhost run --isolate, [run] isolation =
// "process" and rlhost grade use an isolated source instead
// (rl/isolation/isolated_source.hpp): the library is inspected and run in a
// sandboxed worker and never dlopened by the host.
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <rl/host/handles.hpp>
#include <rl/host/host_services.hpp>
#include <rl/host/params.hpp>
#include <rl/host/registry.hpp>
#include <string>

namespace rl::host {

class AgentSource {
 public:
  virtual ~AgentSource() = default;
  // Finds the agent: `plugin` is an id or a path to a .so, `id` the plugin
  // inside the file (may be empty), `base_dir` the scenario's folder for
  // relative paths. The descriptor (for parameter validation) stays valid as
  // long as this source. Throws UsageError or PluginError.
  virtual const rl_plugin_descriptor_t& resolve(const std::string& plugin, const std::string& id,
                                                const std::string& base_dir) = 0;
  // The library file of the resolved agent.
  virtual std::string file() const = 0;
  // Creates the resolved agent. Throws PluginError when it cannot.
  virtual AgentHandle create(const ParamSet& params, const rl_space_t& obs, const rl_space_t& act,
                             const HostServices& host, uint64_t seed) = 0;
};

// The default: dlopen through the registry, in this process.
class InProcessAgents : public AgentSource {
 public:
  explicit InProcessAgents(Registry& registry) : registry_(registry) {}
  const rl_plugin_descriptor_t& resolve(const std::string& plugin, const std::string& id,
                                        const std::string& base_dir) override {
    ref_ = registry_.resolve(plugin, id, RL_PLUGIN_AGENT, base_dir);
    return *ref_.descriptor;
  }
  std::string file() const override { return ref_.library->path(); }
  AgentHandle create(const ParamSet& params, const rl_space_t& obs, const rl_space_t& act,
                     const HostServices& host, uint64_t seed) override {
    return create_agent(ref_, params, obs, act, host, seed);
  }

 private:
  Registry& registry_;
  PluginRef ref_;
};

}  // namespace rl::host
