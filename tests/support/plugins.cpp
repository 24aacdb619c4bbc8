#include "support/plugins.hpp"

#include <rl/host/errors.hpp>

namespace rl::test {

namespace {

host::Registry& registry() {
  static host::Registry r({RL_PLUGIN_DIR});
  return r;
}

toml::table parse_overrides(std::string_view text) {
  try {
    return toml::parse(text, std::string_view("(test overrides)"));
  } catch (const toml::parse_error& e) {
    throw host::UsageError("test overrides: " + std::string(e.description()) +
                           " in: " + std::string(text));
  }
}

// Calls `create(&instance, &err)`; fills `c`, returns the instance (or null).
template <class Instance, class Create>
Instance* create(Plugin::Created& c, Create&& call) {
  Instance* instance = nullptr;
  rl_error_t err{};
  c.status = call(&instance, &err);
  c.message = err.message;
  return instance;
}

template <class Instance>
Instance* require_created(const Plugin::Created& c, Instance* instance, const Plugin& p) {
  if (c.status == RL_STATUS_OK && instance != nullptr) return instance;
  if (instance != nullptr) instance->destroy(instance);
  throw host::PluginError(std::string("plugin '") + p.id() + "' (" + p.ref().library->path() +
                          "): create failed (status " + std::to_string(c.status) +
                          "): " + c.message);
}

using SpaceCall = rl_status_t (*)(const rl_env_t*, rl_space_t*, rl_error_t*);
rl_space_t space(const rl_env_t* env, SpaceCall call, const char* name) {
  rl_space_t s{};
  rl_error_t err{};
  if (call(env, &s, &err) != RL_STATUS_OK)
    throw host::PluginError(std::string(name) + ": " + err.message);
  return s;
}

}  // namespace

std::string plugin_file(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  return std::string(RL_PLUGIN_DIR) + "/" + name;
}

std::shared_ptr<host::PluginLibrary> library(const std::string& file) {
  return registry().open(plugin_file(file));
}

Plugin::Plugin(const std::string& file, const std::string& id) {
  ref_.library = library(file);
  ref_.descriptor = ref_.library->find(id);
  if (ref_.descriptor == nullptr)
    throw host::PluginError("no plugin '" + id + "' in " + ref_.library->path());
}

host::ParamSet params(const rl_plugin_descriptor_t& descriptor, std::string_view overrides) {
  return params(descriptor, parse_overrides(overrides));
}

host::ParamSet params(const rl_plugin_descriptor_t& descriptor, const toml::table& overrides) {
  return host::build_params(descriptor, &overrides, "params", "(test)");
}

host::ParamSet Plugin::params(std::string_view overrides) const {
  return test::params(descriptor(), overrides);
}

host::ParamSet Plugin::params(const toml::table& overrides) const {
  return test::params(descriptor(), overrides);
}

rl_env_t* Plugin::create_env(const host::ParamSet& params, const rl_host_t* host,
                             Created& c) const {
  return create<rl_env_t>(c, [&](rl_env_t** out, rl_error_t* err) {
    return factory()->create_env(factory(), id(), params.c(), host, out, err);
  });
}

rl_agent_t* Plugin::create_agent(const rl_space_t& obs, const rl_space_t& act, uint64_t seed,
                                 const host::ParamSet& params, const rl_host_t* host,
                                 Created& c) const {
  return create<rl_agent_t>(c, [&](rl_agent_t** out, rl_error_t* err) {
    return factory()->create_agent(factory(), id(), params.c(), &obs, &act, host, seed, out, err);
  });
}

host::EnvHandle Plugin::env(std::string_view overrides, const rl_host_t* host) const {
  return env(params(overrides), host);
}

host::EnvHandle Plugin::env(const host::ParamSet& params, const rl_host_t* host) const {
  Created c;
  rl_env_t* e = create_env(params, host, c);
  return host::EnvHandle(require_created(c, e, *this));
}

host::AgentHandle Plugin::agent(const rl_space_t& obs, const rl_space_t& act, uint64_t seed,
                                std::string_view overrides, const rl_host_t* host) const {
  return agent(obs, act, seed, params(overrides), host);
}

host::AgentHandle Plugin::agent(const rl_space_t& obs, const rl_space_t& act, uint64_t seed,
                                const host::ParamSet& params, const rl_host_t* host) const {
  Created c;
  rl_agent_t* a = create_agent(obs, act, seed, params, host, c);
  return host::AgentHandle(require_created(c, a, *this));
}

Plugin::Created Plugin::try_env(const host::ParamSet& params, const rl_host_t* host) const {
  Created c;
  host::EnvHandle e(create_env(params, host, c));
  return c;
}

Plugin::Created Plugin::try_agent(const rl_space_t& obs, const rl_space_t& act, uint64_t seed,
                                  const host::ParamSet& params, const rl_host_t* host) const {
  Created c;
  host::AgentHandle a(create_agent(obs, act, seed, params, host, c));
  return c;
}

rl_space_t observation_space(const rl_env_t* env) {
  return space(env, env->observation_space, "observation_space");
}

rl_space_t action_space(const rl_env_t* env) {
  return space(env, env->action_space, "action_space");
}

}  // namespace rl::test
