#include "epsilon_greedy.hpp"

namespace rl::bandits {

namespace {

const EpsilonGreedyConfig& validated(const EpsilonGreedyConfig& c) {
  if (c.step_size == StepSize::Constant && !(c.alpha > 0.0))
    sdk::bad_param("epsilon_greedy", "alpha", c.alpha,
                   "would never learn; a constant step size needs 0 < alpha <= 1");
  return c;
}

}  // namespace

EpsilonGreedy::EpsilonGreedy(const sdk::Params& params, const sdk::Space& observation,
                             const sdk::Space& action, const sdk::Host&, uint64_t seed)
    : BanditAgent("epsilon_greedy", observation, action, seed),
      config_(validated(EpsilonGreedyConfig::schema.read(params, "epsilon_greedy"))),
      q_(k_, config_.initial_q),
      n_(k_, 0.0) {}

void EpsilonGreedy::start_run() {
  q_.assign(k_, config_.initial_q);
  n_.assign(k_, 0.0);
}

}  // namespace rl::bandits
