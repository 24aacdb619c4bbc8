// rlhost describe ID — parameters and spaces of a plugin.
#include <cstdio>
#include <rl/host/errors.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/host_services.hpp>
#include <rl/host/params.hpp>
#include <rl/host/registry.hpp>
#include <rl/host/spaces.hpp>
#include <rl/host/status.hpp>

#include "commands.hpp"
#include "suggest.hpp"

namespace rl::cli {

int cmd_describe(Args& args, const Globals& globals) {
  if (args.done()) throw host::UsageError("describe needs a plugin id (see rlhost list)");
  const std::string id = args.next();
  if (!args.done())
    throw host::UsageError("describe takes one plugin id; also got '" + args.peek() + "'");
  host::Registry registry(globals.plugin_path);

  host::PluginRef ref;
  std::vector<std::string> problems, ids;
  for (const auto& p : registry.all(&problems)) {
    ids.push_back(p.descriptor->id);
    if (id == p.descriptor->id) ref = p;
  }
  if (host::looks_like_path(id)) {
    auto lib = registry.open(id);
    if (lib->descriptors().empty()) throw host::PluginError("'" + id + "' holds no plugins");
    ref = {lib, lib->descriptors()[0]};
  }
  if (ref.descriptor == nullptr)
    throw host::UsageError("no plugin with id '" + id + "'" + host::did_you_mean(id, ids) +
                           "; available: " + host::join(ids, ", "));

  const rl_plugin_descriptor_t& d = *ref.descriptor;
  std::printf("%s — %s (%s %s)\n", d.id, d.name ? d.name : "", host::kind_name(d.kind),
              d.version ? d.version : "?");
  if (d.description) std::printf("%s\n", d.description);
  std::printf("file: %s (ABI %s)\n\n", ref.library->path().c_str(),
              host::version_string(ref.library->abi_version()).c_str());
  if (d.param_count == 0)
    std::printf("parameters: none\n");
  else
    std::printf("parameters:\n");
  for (size_t i = 0; i < d.param_count; ++i) {
    const rl_param_spec_t& s = d.params[i];
    std::string def = s.default_value                 ? s.default_value
                      : (s.flags & RL_PARAM_REQUIRED) ? "(required)"
                                                      : "(none)";
    std::printf("  %-22s %-18s default %-14s allowed %s\n", s.name, host::param_type_name(s.type),
                def.c_str(), host::allowed_text(s).c_str());
    if (s.doc) std::printf("      %s\n", s.doc);
  }

  if (d.kind == RL_PLUGIN_ENVIRONMENT) {
    try {
      const host::ParamSet params = host::build_params(d, nullptr, "env.params", "(defaults)");
      host::HostServices services;
      host::EnvHandle env = host::create_env(ref, params, services);
      rl_space_t o{}, a{};
      rl_error_t err{};
      host::require_ok(env->observation_space(env.get(), &o, &err), err, d.id, "observation_space");
      host::require_ok(env->action_space(env.get(), &a, &err), err, d.id, "action_space");
      std::printf("\nwith default parameters:\n  observation space  %s\n  action space       %s\n",
                  host::describe_space(o).c_str(), host::describe_space(a).c_str());
    } catch (const std::exception& e) {
      std::printf("\nspaces: depend on parameters (%s)\n", e.what());
    }
  } else {
    std::printf("\nspaces: an agent is created for the environment's spaces\n");
  }
  return 0;
}

}  // namespace rl::cli
