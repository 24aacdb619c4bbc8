#include "env_context.hpp"

#include <rl/host/errors.hpp>
#include <rl/host/spaces.hpp>
#include <rl/host/validate.hpp>

namespace rl::host::check {

EnvHandle EnvContext::create(bool report_success) {
  rl_env_t* env = nullptr;
  rl_error_t err{};
  const rl_status_t st = factory_.create_env(&factory_, d_.id, params_.c(), host_.c(), &env, &err);
  if (st != RL_STATUS_OK || env == nullptr) {
    report_.fail(scope_, "env.create",
                 st != RL_STATUS_OK ? "create with default parameters returned " + status_text(st) +
                                          ": " + message(err)
                                    : "create returned ok but no instance");
    return nullptr;
  }
  EnvHandle h(env);
  validate::Problems problems;
  validate::env(*env, validate::who(&d_), problems);
  if (!problems.empty()) {
    report_.fail(scope_, "env.create", validate::join(problems));
    if (env->destroy == nullptr) h.release();  // cannot be destroyed
    return nullptr;
  }
  if (report_success)
    report_.pass(scope_, "env.create",
                 "created with " + std::to_string(params_.size()) +
                     " parameter value(s) from the defaults and --set");
  return h;
}

bool EnvContext::spaces(const rl_env_t* env, bool report_success) {
  rl_error_t err{};
  rl_status_t st = env->observation_space(env, &obs_, &err);
  if (st == RL_STATUS_OK) st = env->action_space(env, &act_, &err);
  if (st != RL_STATUS_OK) {
    report_.fail(scope_, "env.spaces",
                 "reading a space returned " + status_text(st) + ": " + message(err));
    return false;
  }
  try {
    validate_space(obs_, scope_, "observation");
    validate_space(act_, scope_, "action");
  } catch (const PluginError& e) {
    report_.fail(scope_, "env.spaces", e.what());
    return false;
  }
  if (report_success)
    report_.pass(scope_, "env.spaces",
                 "observation " + describe_space(obs_) + ", action " + describe_space(act_));
  // Keep instance-owned bounds alive: copy them.
  obs_low_.assign(obs_.low, obs_.low ? obs_.low + obs_.size : obs_.low);
  obs_high_.assign(obs_.high, obs_.high ? obs_.high + obs_.size : obs_.high);
  act_low_.assign(act_.low, act_.low ? act_.low + act_.size : act_.low);
  act_high_.assign(act_.high, act_.high ? act_.high + act_.size : act_.high);
  if (obs_.kind == RL_SPACE_BOX) obs_.low = obs_low_.data(), obs_.high = obs_high_.data();
  if (act_.kind == RL_SPACE_BOX) act_.low = act_low_.data(), act_.high = act_high_.data();
  return true;
}

}  // namespace rl::host::check
