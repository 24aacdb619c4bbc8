#include "q_learning.hpp"

namespace rl::td {

QLearning::QLearning(const sdk::Params& params, const sdk::Space& observation,
                     const sdk::Space& action, const sdk::Host& host, uint64_t seed)
    : ControlAgent("q_learning", "mean_abs_td_error", Config::schema.read(params, "q_learning"),
                   host, observation, action, seed) {}

}  // namespace rl::td
