// The grid world's transition function p(s', r | s, a), precomputed for every
// (state, action) at construction: step() draws one uniform and looks up, and
// the tabular model reads the same tables, so the two cannot disagree.
#pragma once

#include <rl/plugin.h>

#include <array>
#include <cstdint>
#include <vector>

#include "config.hpp"
#include "layout.hpp"

namespace rl::gridworld {

enum Action : uint32_t { Up = 0, Right = 1, Down = 2, Left = 3, Stay = 4 };

// One way (state, action) can turn out, as step() applies it.
struct Outcome {
  double cumulative;  // P(this outcome or an earlier one of the same (s, a))
  double reward;
  uint32_t next;     // the agent's cell afterwards (S after a restart trap)
  uint8_t terminal;  // the episode ends
  uint8_t success;   // the agent is on a target
  uint8_t trap;      // the step entered (or stayed in) a trap
  uint8_t boundary;  // the move hit the edge or a wall
};

class Dynamics {
 public:
  static constexpr uint32_t kMaxOutcomes = 3;  // intended and two perpendicular directions

  Dynamics(const Layout& layout, const Config& config);

  uint32_t states() const { return states_; }
  uint32_t actions() const { return actions_; }

  // A state the episode cannot be in: a wall, a terminal target or trap, or
  // a restart trap (never occupied). Its model is a terminal self-loop.
  bool is_dead(uint32_t state) const { return dead_[state] != 0; }

  // step()'s outcome for a uniform draw u in [0, 1).
  const Outcome& sample(uint32_t state, uint32_t action, double u) const {
    // Branch-free: unused slots repeat the last outcome, whose cumulative is 1 > u.
    const Choice& c = step_[state * actions_ + action];
    return c.outcome[(u >= c.outcome[0].cumulative) + (u >= c.outcome[1].cumulative)];
  }
  // The unmerged outcomes of (state, action) in step()'s order.
  std::vector<Outcome> outcomes(uint32_t state, uint32_t action) const;

  // The model's outcomes: outcomes with the same next state, reward and
  // terminal flag merged (probabilities summed).
  void model(uint32_t state, uint32_t action, std::vector<rl_model_outcome_t>& out) const;

 private:
  struct Choice {
    std::array<Outcome, kMaxOutcomes> outcome;
    uint32_t count;
  };
  struct Landing;
  Landing enter(uint32_t cell, const Layout& layout, const Config& config) const;

  uint32_t states_, actions_;
  std::vector<uint8_t> dead_;
  std::vector<Choice> step_;               // [state * actions + action]
  std::vector<rl_model_outcome_t> model_;  // merged, concatenated
  std::vector<uint32_t> model_begin_;      // [state * actions + action], size + 1
};

}  // namespace rl::gridworld
