// A fixed sequence of calls an agent is put through: a probe of random
// observations in both explore modes, training episodes against a tiny
// synthetic environment (random observations from the space, random
// rewards, random episode ends, all seeded), and an evaluation episode.
// Two agents given the same script must choose the same actions.
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rl::host::check {

struct ScriptSize {
  int probe_observations = 25;  // each acted on with explore = 1 and 0
  int training_episodes = 5;
  int max_steps = 30;  // per training episode (then a time limit)
  int eval_steps = 10;
};

struct ScriptRun {
  std::vector<std::vector<double>> actions;  // every action, in call order
  std::string error;                         // the first failed call, or ""
  std::string outside;                       // the first action outside the space, or ""
  int64_t steps = 0;                         // training transitions observed
};

// Runs the script on `agent`; the synthetic environment draws from `seed`.
// With `discrete`, act and observe go through RL_EXT_AGENT_DISCRETE.
ScriptRun run_script(const rl_agent_t* agent, const rl_space_t& observation,
                     const rl_space_t& action, uint64_t seed, const ScriptSize& size = {},
                     const rl_agent_discrete_t* discrete = nullptr);

// "" when both runs chose the same actions bit for bit, else the first difference.
std::string first_difference(const ScriptRun& a, const ScriptRun& b);

}  // namespace rl::host::check
