// A tiny discrete environment and the loop that drives an agent through
// rl_agent_t, the way the host's runner does.
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <string>
#include <vector>

namespace iso_test {

// A corridor of `length` cells: start in cell 0, action 1 moves right and
// action 0 left (walls hold); reaching the last cell pays 1 and ends.
struct Corridor {
  uint64_t length = 8;
  uint64_t cell = 0;
  double reset() { return static_cast<double>(cell = 0); }
  double step(double action, double& reward, bool& terminated) {
    if (action >= 1.0)
      ++cell;
    else if (cell > 0)
      --cell;
    terminated = cell + 1 == length;
    reward = terminated ? 1.0 : 0.0;
    return static_cast<double>(cell);
  }
  rl_space_t observation_space() const {
    rl_space_t s{};
    s.kind = RL_SPACE_DISCRETE;
    s.n = length;
    s.size = 1;
    return s;
  }
  static rl_space_t action_space() {
    rl_space_t s{};
    s.kind = RL_SPACE_DISCRETE;
    s.n = 2;
    s.size = 1;
    return s;
  }
};

struct RunResult {
  rl_status_t status = RL_STATUS_OK;
  std::string message;  // of the first failed call
  uint64_t steps = 0;
  std::vector<double> returns;  // one per finished episode
  std::vector<double> actions;  // every action taken, in order
};

// Runs `episodes` episodes (training when `training`), at most `max_steps`
// each; stops at the first failed call.
inline RunResult run(const rl_agent_t* agent, Corridor& env, int episodes, int max_steps,
                     bool training) {
  RunResult r;
  rl_error_t err{};
  auto failed = [&](rl_status_t st) {
    if (st == RL_STATUS_OK) return false;
    r.status = st;
    r.message = err.message;
    return true;
  };
  for (int e = 0; e < episodes; ++e) {
    if (failed(agent->begin_episode(agent, training, &err))) return r;
    double obs = env.reset(), ret = 0;
    uint32_t reason = RL_EPISODE_TIME_LIMIT;
    for (int t = 0; t < max_steps; ++t) {
      double action = -1;
      if (failed(agent->act(agent, &obs, 1, training, &action, 1, &err))) return r;
      r.actions.push_back(action);
      double reward = 0;
      bool terminated = false;
      const double next = env.step(action, reward, terminated);
      ++r.steps;
      ret += reward;
      if (training) {
        const rl_transition_t tr{&action, 1, reward, &next, 1, terminated, 0, {}};
        if (failed(agent->observe(agent, &tr, &err))) return r;
      }
      obs = next;
      if (terminated) {
        reason = RL_EPISODE_TERMINATED;
        break;
      }
    }
    if (failed(agent->end_episode(agent, reason, &err))) return r;
    r.returns.push_back(ret);
  }
  return r;
}

}  // namespace iso_test
