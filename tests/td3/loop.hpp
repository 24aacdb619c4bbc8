// A minimal episode loop with the host's call order, for driving an
// environment and an agent class directly (no plugin loading).
#pragma once

#include <cstdint>
#include <rl/sdk.hpp>
#include <vector>

namespace rl::test {

struct LoopResult {
  std::vector<double> returns;  // one per finished episode
  std::vector<double> success;  // the env's `success` metric per episode
  int64_t steps = 0;
};

// Splitmix-style mix so episode seeds differ across runs and episodes.
inline uint64_t episode_seed(uint64_t run_seed, uint64_t phase, uint64_t episode) {
  uint64_t z = run_seed * 0x9e3779b97f4a7c15ULL + phase * 0xbf58476d1ce4e5b9ULL + episode + 1;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Trains for `steps` environment steps (the last episode may be cut short
// and ended as aborted) or evaluates `episodes` whole episodes.
inline LoopResult run(sdk::Env& env, sdk::Agent& agent, bool training, int64_t steps,
                      int64_t episodes, uint64_t run_seed, int64_t first_episode = 0) {
  const auto obs_size = env.observation_space().size();
  const auto act_size = env.action_space().size();
  std::vector<double> obs(obs_size), next(obs_size), action(act_size);
  LoopResult out;
  std::vector<sdk::Metric> metrics;
  for (int64_t k = first_episode;; ++k) {
    if (training ? out.steps >= steps : k - first_episode >= episodes) break;
    agent.begin_episode(training);
    env.reset(episode_seed(run_seed, training ? 0 : 1, static_cast<uint64_t>(k)), obs);
    double ret = 0.0;
    rl_episode_end_t reason = RL_EPISODE_ABORTED;
    while (!training || out.steps < steps) {
      agent.act(obs, training, action);
      const sdk::StepResult r = env.step(action, next);
      ret += r.reward;
      ++out.steps;
      if (training) agent.observe({action, r.reward, next, r.terminated, r.truncated});
      obs = next;
      if (r.terminated || r.truncated) {
        reason = r.terminated ? RL_EPISODE_TERMINATED : RL_EPISODE_TRUNCATED;
        break;
      }
    }
    agent.end_episode(reason);
    if (reason == RL_EPISODE_ABORTED) break;
    out.returns.push_back(ret);
    metrics.clear();
    env.episode_metrics(metrics);
    for (const auto& m : metrics)
      if (std::string(m.name) == "success") out.success.push_back(m.value);
  }
  return out;
}

inline double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace rl::test
