// Test support: small MDPs, a fake host offering their model, parameter sets
// built from a plugin's real schema, an episode loop, checkpoint bytes.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <rl/host/plugin_library.hpp>
#include <rl/sdk.hpp>
#include <string>
#include <support/checkpoint.hpp>
#include <support/param_builder.hpp>
#include <support/play.hpp>
#include <support/test_host.hpp>
#include <vector>

namespace tabular_test {

using rl::sdk::TabularMdp;

// An MDP under construction.
struct MdpBuilder {
  TabularMdp mdp;
  MdpBuilder(uint64_t states, uint64_t actions);
  MdpBuilder& add(uint64_t s, uint64_t a, double p, uint64_t next, double r, bool terminal);
  // The terminal (or unreachable) convention: a self-loop, p = 1, r = 0, terminal.
  MdpBuilder& absorbing(uint64_t s);
};

// States 0..n−1, goal n−1. Action 0 ("left"): to max(s − 1, 0), reward 0.
// Action 1 ("right"): to s + 1 with probability p, else stay; entering the
// goal pays 1 and ends the episode.
TabularMdp chain(uint64_t n, double p);

// A deterministic grid, 4 actions (0 up, 1 right, 2 down, 3 left); '#' walls,
// 'G' the terminal goal; every move (bumps included) pays `step_reward`.
TabularMdp grid(const std::vector<std::string>& layout, double step_reward);

// Gymnasium's FrozenLake on `map` ('S' start, 'F' frozen, 'H' hole, 'G' goal):
// actions 0 up, 1 right, 2 down, 3 left; each move goes the intended way or
// to either side with probability 1/3 each (edges keep the agent in place);
// holes and the goal end the episode; reward 1 on reaching the goal only.
TabularMdp frozen_lake(const std::vector<std::string>& map);

// A random MDP: every (s, a) has 1..3 outcomes with random probabilities,
// rewards in [−1, 1]; the last state is terminal and entering it ends the episode.
TabularMdp random_mdp(uint64_t states, uint64_t actions, uint64_t seed);

// Solves A x = b (n × n, row-major) by Gaussian elimination with partial pivoting.
std::vector<double> solve(std::vector<double> a, std::vector<double> b);

// Offers RL_HOST_EXT_ENV_MODEL for `mdp` (or no model when it is null) and
// keeps what plugins log: the tests' one test host, over `mdp`.
class FakeHost : public rl::test::TestHost {
 public:
  explicit FakeHost(const TabularMdp* mdp = nullptr);
};

// A plugin library, loaded by the host's loader (kept open for the whole test run).
struct PluginLib {
  explicit PluginLib(const std::string& file);
  const rl_plugin_descriptor_t& descriptor(const char* id) const;
  std::shared_ptr<rl::host::PluginLibrary> library;
  const rl_plugin_factory_t* factory = nullptr;
};
const PluginLib& dp_lib();
const PluginLib& td_lib();
const PluginLib& mc_lib();

// A plugin's parameters: the schema's defaults, then what the test sets,
// built by the host's build_params. Setting a name the schema lacks throws,
// so tests cannot use stale names.
using ParamSet = rl::test::ParamBuilder;

// Samples an MDP's dynamics with rl::sdk::Rng, as an environment object the
// host's episode loop plays (rl::test::Play, support/play.hpp).
class MdpEnv : public rl::sdk::Env {
 public:
  MdpEnv(const TabularMdp& mdp, uint64_t start) : mdp_(mdp), start_(start) {}
  rl::sdk::Space observation_space() const override;
  rl::sdk::Space action_space() const override;
  void reset(uint64_t seed, std::span<double> obs) override;
  rl::sdk::StepResult step(std::span<const double> action, std::span<double> obs) override;

 private:
  const TabularMdp& mdp_;
  uint64_t start_;
  uint64_t s_ = 0;
  rl::sdk::Rng rng_;
};

// The agent's checkpoint bytes, and loading them back.
using rl::test::load_bytes;
using rl::test::save_bytes;

// The actions a with q(s, a) within `tolerance` of max_a q(s, a).
std::vector<uint64_t> best_actions(const std::vector<double>& q_row, double tolerance);

}  // namespace tabular_test
