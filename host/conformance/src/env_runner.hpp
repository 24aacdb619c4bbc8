// Drives an environment through the C ABI with seeded random actions and
// records everything it reports, so that two runs can be compared.
#pragma once

#include <rl/plugin.h>

#include <rl/sdk/random.hpp>
#include <string>
#include <vector>

#include "support.hpp"

namespace rl::host::check {

// One reset or step as the environment reported it.
struct EnvEvent {
  bool is_reset;
  uint64_t seed;               // reset seed (resets only)
  std::vector<double> action;  // steps only
  std::vector<double> observation;
  double reward = 0.0;
  uint8_t terminated = 0, truncated = 0;
};

class EnvRunner {
 public:
  EnvRunner(const rl_env_t* env, const rl_space_t& observation, const rl_space_t& action,
            uint64_t seed);
  // Steps `steps` times, resetting first and after every episode end with
  // the next derived seed. Returns false (and sets error()) on a failed call.
  bool run(int64_t steps);
  bool reset();
  bool step();
  // Steps one episode until it ends, at most `budget` steps; `ended` says
  // whether it did.
  bool run_episode(int64_t budget, bool& ended);

  void retarget(const rl_env_t* env) { env_ = env; }  // continue on another instance
  // Steps through RL_EXT_ENV_DISCRETE (integer action and state) from now on.
  void use_discrete(const rl_env_discrete_t* ext) { discrete_ = ext; }
  bool episode_over() const { return need_reset_; }
  const std::vector<EnvEvent>& events() const { return events_; }
  void clear_events() { events_.clear(); }
  const std::string& error() const { return error_; }

 private:
  const rl_env_t* env_;
  const rl_env_discrete_t* discrete_ = nullptr;
  rl_space_t observation_, action_;
  sdk::Rng rng_;
  uint64_t seed_;
  uint64_t episode_ = 0;
  bool need_reset_ = true;
  std::vector<EnvEvent> events_;
  std::string error_;
};

// "" when the two records agree bit for bit, else the first difference.
std::string first_difference(const std::vector<EnvEvent>& a, const std::vector<EnvEvent>& b);

}  // namespace rl::host::check
