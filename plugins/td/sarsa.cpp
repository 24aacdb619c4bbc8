#include "sarsa.hpp"

namespace rl::td {

Sarsa::Sarsa(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
             const sdk::Host& host, uint64_t seed)
    : ControlAgent("sarsa", "mean_abs_td_error", Config::schema.read(params, "sarsa"), host,
                   observation, action, seed) {}

void Sarsa::begin_episode(bool training) {
  ControlAgent::begin_episode(training);
  has_next_ = false;
}

}  // namespace rl::td
