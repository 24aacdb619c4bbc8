// rl/host/handles.hpp — owning handles for plugin instances, and creating
// them through a plugin's factory.
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <memory>
#include <rl/host/host_services.hpp>
#include <rl/host/params.hpp>
#include <rl/host/registry.hpp>

namespace rl::host {

struct EnvDeleter {
  void operator()(const rl_env_t* e) const { e->destroy(e); }
};
struct AgentDeleter {
  void operator()(const rl_agent_t* a) const { a->destroy(a); }
};
using EnvHandle = std::unique_ptr<const rl_env_t, EnvDeleter>;
using AgentHandle = std::unique_ptr<const rl_agent_t, AgentDeleter>;

// Creates an instance of the plugin `ref`; throws PluginError naming the
// plugin and its file when create fails or returns no instance, and its
// subclass ParamsRefused when create returns RL_STATUS_INVALID_ARGUMENT (the
// runner reports that as a bad scenario, exit status 2).
EnvHandle create_env(const PluginRef& ref, const ParamSet& params, const HostServices& host);
AgentHandle create_agent(const PluginRef& ref, const ParamSet& params, const rl_space_t& obs,
                         const rl_space_t& act, const HostServices& host, uint64_t seed);

}  // namespace rl::host
