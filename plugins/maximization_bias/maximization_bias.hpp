// The maximization-bias MDP (S&B example 6.7, figure 6.5): the episode starts
// in A; "right" ends it with reward 0; "left" moves to B with reward 0, from
// where every action ends it with a reward drawn from N(mean_b, 1) (mean_b =
// −0.1: left is worse on average). States 0 = A, 1 = B, 2 = the end.
//
// The action space is the same in every state (the ABI has no per-state
// action sets): `actions` actions, all of them B's. In A the last
// `left_actions` of them go left and the others right (greedy ties go to the
// lowest index, i.e. right).
#pragma once

#include <rl/sdk.hpp>

namespace rl::maximization_bias {

struct Config {
  int64_t actions;
  int64_t left_actions;
  double mean_b;

  static constexpr auto schema = sdk::schema<Config>(
      sdk::param("actions", &Config::actions, int64_t{10})
          .range(2, 1 << 20)
          .doc(
              "Actions in B, and in A (of which the last left_actions go left, the others right)."),
      sdk::param("left_actions", &Config::left_actions, int64_t{5})
          .range(1, 1 << 20)
          .doc("How many of A's actions go left (fewer than actions; 5 of 10: a random action goes "
               "left with probability 1/2, as from the book's two-action A)."),
      sdk::param("mean_b", &Config::mean_b, -0.1)
          .range(-1e6, 1e6)
          .doc("The mean of the N(mean_b, 1) reward of every action in B."));
};

enum State : uint32_t { A = 0, B = 1, End = 2 };

class MaximizationBias final : public sdk::Env,
                               public sdk::DiscreteEnv,
                               public sdk::AnsiRender,
                               public sdk::Checkpointable {
 public:
  explicit MaximizationBias(const Config& config);
  MaximizationBias(const sdk::Params& params, const sdk::Host& host);

  sdk::Space observation_space() const override { return sdk::Space::discrete(3); }
  sdk::Space action_space() const override {
    return sdk::Space::discrete(static_cast<uint64_t>(config_.actions));
  }
  void reset(uint64_t seed, std::span<double> observation) override {
    reset(seed);
    observation[0] = A;
  }
  sdk::StepResult step(std::span<const double> action, std::span<double> observation) override {
    uint64_t s;
    const sdk::StepResult r = step_discrete(static_cast<uint64_t>(action[0]), s);
    observation[0] = static_cast<double>(s);
    return r;
  }
  sdk::StepResult step_discrete(uint64_t action, uint64_t& state) override;
  // left: 1 when the action in A went left; success: 1 when it went right
  // (the optimal choice).
  void episode_metrics(std::vector<sdk::Metric>& out) const override;

  void reset(uint64_t seed);
  // Whether `action` taken in A goes left.
  bool goes_left(uint64_t action) const {
    return action >= static_cast<uint64_t>(config_.actions - config_.left_actions);
  }

  std::string render_ansi() const override;
  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;

 private:
  Config config_;
  sdk::Rng rng_;
  uint32_t state_ = A;
  uint8_t left_ = 0;
};

}  // namespace rl::maximization_bias
