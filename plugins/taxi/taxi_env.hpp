// Gymnasium's Taxi-v3 (gymnasium/envs/toy_text/taxi.py): 500 states
// ((row · 5 + col) · 5 + passenger) · 4 + destination, actions 0 south,
// 1 north, 2 east, 3 west, 4 pickup, 5 drop-off; −1 per step, +20 for the
// delivery (which ends the episode), −10 for an illegal pickup or drop-off.
// An episode starts uniformly in one of the 300 states with the passenger
// waiting at R, G, Y or B and a destination elsewhere. Gymnasium's TimeLimit
// of 200 steps is the scenario's max_steps_per_episode.
#pragma once

#include <optional>
#include <rl/sdk.hpp>

#include "dynamics.hpp"

namespace rl::taxi {

class Taxi final : public sdk::Env,
                   public sdk::DiscreteEnv,
                   public sdk::TabularModel,
                   public sdk::AnsiRender,
                   public sdk::Checkpointable {
 public:
  Taxi() = default;
  Taxi(const sdk::Params&, const sdk::Host&) {}

  // sdk::Env
  sdk::Space observation_space() const override { return sdk::Space::discrete(kStates); }
  sdk::Space action_space() const override { return sdk::Space::discrete(kActions); }
  void reset(uint64_t seed, std::span<double> observation) override {
    observation[0] = reset(seed);
  }
  sdk::StepResult step(std::span<const double> action, std::span<double> observation) override {
    const Outcome& o = step(static_cast<uint32_t>(action[0]));
    observation[0] = o.next;
    return {o.reward, o.terminated, false};
  }
  // sdk::DiscreteEnv
  sdk::StepResult step_discrete(uint64_t action, uint64_t& state) override {
    const Outcome& o = step(static_cast<uint32_t>(action));
    state = o.next;
    return {o.reward, o.terminated, false};
  }
  // success (the passenger delivered), illegal_actions (pickups and
  // drop-offs that paid −10).
  void episode_metrics(std::vector<sdk::Metric>& out) const override;

  // The same without spans, for tests: returns the first state.
  uint32_t reset(uint64_t seed);
  const Outcome& step(uint32_t action) {
    const Outcome& o = dynamics().at(state_, action);
    state_ = o.next;
    last_action_ = action;
    success_ |= o.terminated;
    illegal_ += o.reward == -10.0;
    return o;
  }
  uint32_t state() const { return state_; }
  // Puts the taxi in `state` (tests). Throws sdk::invalid_argument outside 0..499.
  void place(uint32_t state);

  // sdk::TabularModel: Gymnasium's P, one outcome of probability 1 each.
  uint64_t model_states() const override { return kStates; }
  uint64_t model_actions() const override { return kActions; }
  void model_outcomes(uint64_t state, uint64_t action,
                      std::vector<rl_model_outcome_t>& out) const override;

  // sdk::AnsiRender: Gymnasium's render_mode="ansi" text.
  std::string render_ansi() const override;

  // sdk::Checkpointable
  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;

  static const Dynamics& dynamics();

 private:
  sdk::Rng rng_;
  uint32_t state_ = 0;
  std::optional<uint32_t> last_action_;
  uint8_t success_ = 0;
  uint64_t illegal_ = 0;
};

}  // namespace rl::taxi
