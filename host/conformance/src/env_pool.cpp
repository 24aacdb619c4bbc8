#include "env_pool.hpp"

#include <rl/host/errors.hpp>
#include <rl/host/params.hpp>
#include <rl/host/spaces.hpp>
#include <rl/host/validate.hpp>
#include <set>

namespace rl::host::check {

std::string EnvPool::add(const rl_plugin_factory_t& factory, const rl_plugin_descriptor_t& d) {
  for (const auto& s : spaces_)
    if (s.label == std::string("env:") + d.id) return "";  // already there
  try {
    const ParamSet params = check_params(d, options_, "env.params");
    rl_env_t* env = nullptr;
    rl_error_t err{};
    const rl_status_t st = factory.create_env(&factory, d.id, params.c(), host_.c(), &env, &err);
    if (st != RL_STATUS_OK || env == nullptr)
      return "create returned " + status_text(st) + ": " + message(err);
    validate::Problems problems;
    validate::env(*env, validate::who(&d), problems);
    if (!problems.empty()) {
      if (env->destroy != nullptr) env->destroy(env);
      return validate::join(problems);
    }
    envs_.emplace_back(env);
    EnvSpaces s;
    s.label = std::string("env:") + d.id;
    s.env = env;
    if (env->observation_space(env, &s.observation, &err) != RL_STATUS_OK ||
        env->action_space(env, &s.action, &err) != RL_STATUS_OK)
      return "reading its spaces failed: " + message(err);
    validate_space(s.observation, d.id, "observation");
    validate_space(s.action, d.id, "action");
    spaces_.push_back(s);
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

void EnvPool::add_factory(const rl_plugin_factory_t& factory) {
  const uint32_t n = factory.count(&factory);
  for (uint32_t i = 0; i < n; ++i) {
    const rl_plugin_descriptor_t* d = factory.descriptor(&factory, i);
    if (d != nullptr && d->id != nullptr && d->id[0] != '\0' && d->kind == RL_PLUGIN_ENVIRONMENT)
      add(factory, *d);
  }
}

void EnvPool::add_library(const std::string& path, Report& report) {
  std::shared_ptr<PluginLibrary> lib;
  try {
    lib = PluginLibrary::open(path);
  } catch (const PluginError& e) {
    report.fail("--env", "load", e.what());
    return;
  }
  libraries_.push_back(lib);
  size_t added = 0;
  for (const auto* d : lib->descriptors()) {
    if (d->kind != RL_PLUGIN_ENVIRONMENT) continue;
    const std::string why = add(*lib->factory(), *d);
    if (!why.empty())
      report.fail("--env", std::string("env:") + d->id,
                  "cannot be created with its parameters: " + why);
    else
      ++added;
  }
  if (added == 0)
    report.fail("--env", "load",
                "'" + path + "' offers no environment that can be created with default parameters");
  else
    report.pass("--env", "load",
                path + ": " + std::to_string(added) +
                    " environment(s) whose spaces agents are also checked with");
}

}  // namespace rl::host::check
