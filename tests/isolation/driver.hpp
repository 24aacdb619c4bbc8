// A tiny discrete environment, and its episodes with an agent (in process or
// isolated) played by the host's own episode loop (rl::test::Episodes).
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <rl/host/errors.hpp>
#include <rl/sdk.hpp>
#include <string>
#include <support/play.hpp>
#include <vector>

namespace iso_test {

// A corridor of `length` cells: start in cell 0, action 1 moves right and
// action 0 left (walls hold); reaching the last cell pays 1 and ends. It
// keeps every action it was given, in order.
class Corridor : public rl::sdk::Env {
 public:
  uint64_t length = 8;
  std::vector<double> actions;

  rl::sdk::Space observation_space() const override { return rl::sdk::Space::discrete(length); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t, std::span<double> obs) override { obs[0] = static_cast<double>(cell_ = 0); }
  rl::sdk::StepResult step(std::span<const double> action, std::span<double> obs) override {
    actions.push_back(action[0]);
    if (action[0] >= 1.0)
      ++cell_;
    else if (cell_ > 0)
      --cell_;
    obs[0] = static_cast<double>(cell_);
    const bool terminated = cell_ + 1 == length;
    return {terminated ? 1.0 : 0.0, terminated, false};
  }
  rl_space_t observation_space_c() const { return observation_space().to_c(); }
  static rl_space_t action_space_c() { return rl::sdk::Space::discrete(2).to_c(); }

 private:
  uint64_t cell_ = 0;
};

struct RunResult {
  bool ok = true;
  std::string message;  // the host's error, when a call failed
  uint64_t steps = 0;
  std::vector<double> returns;  // one per finished episode
  std::vector<double> actions;  // every action taken, in order
};

// Runs `episodes` episodes (training when `training`), at most `max_steps`
// each, seed 1; stops at the first failed call.
inline RunResult run(const rl_agent_t* agent, Corridor& env, int episodes, int max_steps,
                     bool training) {
  RunResult r;
  env.actions.clear();
  const rl::host::EnvHandle env_c = rl::test::borrowed(env);
  rl::test::Episodes play(env_c.get(), agent, 1);
  try {
    for (int e = 0; e < episodes; ++e) {
      const auto rec = training ? play.train(1, max_steps).at(0) : play.run(false, e, max_steps);
      r.steps += static_cast<uint64_t>(rec.steps);
      r.returns.push_back(rec.episode_return);
    }
  } catch (const rl::host::PluginError& e) {
    r.ok = false;
    r.message = e.what();
  }
  r.actions = env.actions;
  return r;
}

}  // namespace iso_test
