#include "config.hpp"

#include <string>

namespace rl::bandit {

void Config::validate() const {
  if (probabilities) {
    if (distribution != Distribution::Bernoulli)
      throw sdk::invalid_argument(
          "bandit: 'probabilities' is given but distribution = \"gaussian\"; it applies only to "
          "distribution = \"bernoulli\"");
    if (static_cast<int64_t>(probabilities->size()) != arms)
      throw sdk::invalid_argument(
          "bandit: 'probabilities' has " + std::to_string(probabilities->size()) +
          " values; it needs one per arm (arms = " + std::to_string(arms) + ")");
  }
  if (walk_std > 0.0 && distribution != Distribution::Gaussian)
    sdk::bad_param("bandit", "walk_std", walk_std,
                   "a random walk applies only to distribution = \"gaussian\"; use 0");
  if (final_window > steps)
    sdk::bad_param("bandit", "final_window", static_cast<double>(final_window),
                   "must not exceed steps (" + std::to_string(steps) + ")");
}

}  // namespace rl::bandit
