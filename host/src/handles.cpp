#include <cstring>
#include <rl/host/errors.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/status.hpp>
#include <rl/host/validate.hpp>
#include <type_traits>

namespace rl::host {

namespace {
std::string who(const PluginRef& ref) {
  return std::string(kind_name(ref.descriptor->kind)) + " '" + ref.descriptor->id + "' (" +
         ref.library->path() + ")";
}
// Refuses an instance with a NULL member (destroying it when it can).
template <class T>
void check_instance(const PluginRef& ref, T* instance) {
  validate::Problems problems;
  if constexpr (std::is_same_v<T, rl_env_t>)
    validate::env(*instance, validate::who(ref.descriptor), problems);
  else
    validate::agent(*instance, validate::who(ref.descriptor), problems);
  if (problems.empty()) return;
  if (instance->destroy != nullptr) instance->destroy(instance);
  throw_problems(ref.library->path(), problems);
}
// Like require_ok, but a refusal of the parameters is a ParamsRefused.
void require_created(rl_status_t status, const rl_error_t& err, const std::string& who) {
  if (status == RL_STATUS_INVALID_ARGUMENT) {
    std::string msg(err.message, strnlen(err.message, sizeof err.message));
    if (msg.empty()) msg = "(no message)";
    throw ParamsRefused(who + ": create failed (" + status_name(status) + "): " + msg);
  }
  require_ok(status, err, who, "create");
}
}  // namespace

EnvHandle create_env(const PluginRef& ref, const ParamSet& params, const HostServices& host) {
  rl_env_t* env = nullptr;
  rl_error_t err{};
  const auto* f = ref.library->factory();
  require_created(f->create_env(f, ref.descriptor->id, params.c(), host.c(), &env, &err), err,
                  who(ref));
  if (env == nullptr) throw PluginError(who(ref) + ": create returned no instance");
  check_instance(ref, env);
  return EnvHandle(env);
}

AgentHandle create_agent(const PluginRef& ref, const ParamSet& params, const rl_space_t& obs,
                         const rl_space_t& act, const HostServices& host, uint64_t seed) {
  rl_agent_t* agent = nullptr;
  rl_error_t err{};
  const auto* f = ref.library->factory();
  require_created(
      f->create_agent(f, ref.descriptor->id, params.c(), &obs, &act, host.c(), seed, &agent, &err),
      err, who(ref));
  if (agent == nullptr) throw PluginError(who(ref) + ": create returned no instance");
  check_instance(ref, agent);
  return AgentHandle(agent);
}

}  // namespace rl::host
