#include "dynamics.hpp"

namespace rl::gridworld {

struct Dynamics::Landing {
  uint32_t next;
  double reward;
  bool terminal, success, trap;
};

// The reward is that of the cell entered or stayed in.
Dynamics::Landing Dynamics::enter(uint32_t cell, const Layout& layout, const Config& config) const {
  switch (layout.at(cell)) {
    case Cell::Target:
      return {cell, config.reward_target, config.target_terminal, true, false};
    case Cell::Trap:
      switch (config.trap) {
        case TrapMode::Penalty:
          return {cell, config.reward_trap, false, false, true};
        case TrapMode::Terminal:
          return {cell, config.reward_trap, true, false, true};
        case TrapMode::Restart:
          return {layout.start(), config.reward_trap, false, false, true};
      }
      break;
    default:
      break;
  }
  return {cell, config.reward_step, false, false, false};
}

Dynamics::Dynamics(const Layout& layout, const Config& config)
    : states_(layout.cells()), actions_(static_cast<uint32_t>(config.actions)) {
  dead_.resize(states_);
  for (uint32_t s = 0; s < states_; ++s) {
    const Cell cell = layout.at(s);
    dead_[s] = cell == Cell::Wall || (cell == Cell::Target && config.target_terminal) ||
               (cell == Cell::Trap && config.trap != TrapMode::Penalty);
  }

  // The cell reached from s in direction d, or s itself when the move is blocked.
  const auto move = [&](uint32_t s, uint32_t d, bool& blocked) {
    int64_t r = s / layout.cols(), c = s % layout.cols();
    r += d == Down ? 1 : d == Up ? -1 : 0;
    c += d == Right ? 1 : d == Left ? -1 : 0;
    blocked = r < 0 || c < 0 || r >= layout.rows() || c >= layout.cols() ||
              layout.at(static_cast<uint32_t>(r), static_cast<uint32_t>(c)) == Cell::Wall;
    return blocked ? s : static_cast<uint32_t>(r * layout.cols() + c);
  };

  step_.resize(size_t{states_} * actions_);
  model_begin_.reserve(step_.size() + 1);
  for (uint32_t s = 0; s < states_; ++s) {
    for (uint32_t a = 0; a < actions_; ++a) {
      Choice& choice = step_[s * actions_ + a];
      choice.count = 0;
      double total = 0.0;
      double probability_of[kMaxOutcomes] = {};
      const auto add = [&](double p, uint32_t next, double reward, bool terminal, bool success,
                           bool trap, bool boundary) {
        total += p;
        probability_of[choice.count] = p;
        choice.outcome[choice.count++] = {total, reward, next, terminal, success, trap, boundary};
      };
      if (dead_[s]) {
        add(1.0, s, 0.0, true, false, false, false);  // Gymnasium's terminal self-loop
      } else if (layout.at(s) == Cell::Target) {
        add(1.0, s, config.reward_target, false, true, false, false);  // absorbing target
      } else if (a == Stay) {
        const Landing l = enter(s, layout, config);  // stay never slips
        add(1.0, l.next, l.reward, l.terminal, l.success, l.trap, false);
      } else {
        // Intended direction with 1 - slip, each perpendicular one with slip / 2.
        const uint32_t direction[] = {a, (a + 1) % 4, (a + 3) % 4};
        const double probability[] = {1.0 - config.slip, config.slip / 2, config.slip / 2};
        for (int k = 0; k < 3; ++k) {
          if (probability[k] <= 0.0) continue;
          bool blocked = false;
          const uint32_t target = move(s, direction[k], blocked);
          if (blocked) {
            add(probability[k], s, config.reward_boundary, false, false, false, true);
          } else {
            const Landing l = enter(target, layout, config);
            add(probability[k], l.next, l.reward, l.terminal, l.success, l.trap, false);
          }
        }
      }
      choice.outcome[choice.count - 1].cumulative = 1.0;  // no gap from rounding
      for (uint32_t k = choice.count; k < kMaxOutcomes; ++k)
        choice.outcome[k] = choice.outcome[choice.count - 1];  // for sample()

      // The model: merge outcomes that look alike to an MDP solver.
      model_begin_.push_back(static_cast<uint32_t>(model_.size()));
      const size_t first = model_.size();
      for (uint32_t i = 0; i < choice.count; ++i) {
        const Outcome& o = choice.outcome[i];
        const double p = probability_of[i];
        bool merged = false;
        for (size_t j = first; j < model_.size(); ++j) {
          if (model_[j].next_state == o.next && model_[j].reward == o.reward &&
              model_[j].terminal == o.terminal) {
            model_[j].probability += p;
            merged = true;
            break;
          }
        }
        if (!merged) {
          rl_model_outcome_t m{};
          m.probability = p;
          m.next_state = o.next;
          m.reward = o.reward;
          m.terminal = o.terminal;
          model_.push_back(m);
        }
      }
    }
  }
  model_begin_.push_back(static_cast<uint32_t>(model_.size()));
}

std::vector<Outcome> Dynamics::outcomes(uint32_t state, uint32_t action) const {
  const Choice& c = step_[state * actions_ + action];
  return {c.outcome.begin(), c.outcome.begin() + c.count};
}

void Dynamics::model(uint32_t state, uint32_t action, std::vector<rl_model_outcome_t>& out) const {
  const size_t i = size_t{state} * actions_ + action;
  out.insert(out.end(), model_.begin() + model_begin_[i], model_.begin() + model_begin_[i + 1]);
}

}  // namespace rl::gridworld
