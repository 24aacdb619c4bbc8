#include "env_runner.hpp"

#include <cstring>
#include <rl/host/seeds.hpp>

namespace rl::host::check {

EnvRunner::EnvRunner(const rl_env_t* env, const rl_space_t& observation, const rl_space_t& action,
                     uint64_t seed)
    : env_(env),
      observation_(observation),
      action_(action),
      rng_(derive(seed, "actions")),
      seed_(seed) {}

bool EnvRunner::reset() {
  EnvEvent e{true, derive(seed_, "reset", episode_++), {}, std::vector<double>(observation_.size)};
  rl_error_t err{};
  const rl_status_t st =
      env_->reset(env_, e.seed, e.observation.data(), e.observation.size(), &err);
  if (st != RL_STATUS_OK) {
    error_ =
        "reset(" + std::to_string(e.seed) + ") returned " + status_text(st) + ": " + message(err);
    return false;
  }
  events_.push_back(std::move(e));
  need_reset_ = false;
  return true;
}

bool EnvRunner::step() {
  EnvEvent e{false, 0, sample(action_, rng_), std::vector<double>(observation_.size)};
  rl_step_result_t r{};
  rl_error_t err{};
  rl_status_t st;
  if (discrete_ != nullptr) {
    uint64_t state = 0;
    st = discrete_->step(env_, static_cast<uint64_t>(e.action[0]), &state, &r, &err);
    e.observation[0] = static_cast<double>(state);
  } else {
    st = env_->step(env_, e.action.data(), e.action.size(), e.observation.data(),
                    e.observation.size(), &r, &err);
  }
  if (st != RL_STATUS_OK) {
    error_ = "step(" + values_text(e.action) + ") after " + std::to_string(events_.size()) +
             " calls returned " + status_text(st) + ": " + message(err);
    return false;
  }
  e.reward = r.reward;
  e.terminated = r.terminated;
  e.truncated = r.truncated;
  need_reset_ = r.terminated || r.truncated;
  events_.push_back(std::move(e));
  return true;
}

bool EnvRunner::run(int64_t steps) {
  for (int64_t i = 0; i < steps; ++i) {
    if (need_reset_ && !reset()) return false;
    if (!step()) return false;
  }
  return true;
}

bool EnvRunner::run_episode(int64_t budget, bool& ended) {
  ended = false;
  if (!reset()) return false;
  for (int64_t i = 0; i < budget; ++i) {
    if (!step()) return false;
    if (need_reset_) {
      ended = true;
      return true;
    }
  }
  return true;
}

std::string first_difference(const std::vector<EnvEvent>& a, const std::vector<EnvEvent>& b) {
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    const EnvEvent &x = a[i], &y = b[i];
    const std::string at = (x.is_reset ? "reset(" + std::to_string(x.seed) + ")" : "step") +
                           " (call " + std::to_string(i + 1) + ")";
    if (!same_bits(x.observation, y.observation))
      return at + ": observation " + values_text(x.observation) + " vs " +
             values_text(y.observation);
    if (std::memcmp(&x.reward, &y.reward, sizeof(double)) != 0)
      return at + ": reward " + std::to_string(x.reward) + " vs " + std::to_string(y.reward);
    if (x.terminated != y.terminated || x.truncated != y.truncated)
      return at + ": terminated/truncated " + std::to_string(x.terminated) + "/" +
             std::to_string(x.truncated) + " vs " + std::to_string(y.terminated) + "/" +
             std::to_string(y.truncated);
  }
  if (a.size() != b.size())
    return "one run made " + std::to_string(a.size()) + " calls, the other " +
           std::to_string(b.size());
  return "";
}

}  // namespace rl::host::check
