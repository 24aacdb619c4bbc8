#include "constant_agent.hpp"

#include <algorithm>
#include <string>

#include "config.hpp"

namespace rl::baselines {

ConstantAgent::ConstantAgent(const sdk::Params& params, const sdk::Space&, const sdk::Space& action,
                             const sdk::Host&, uint64_t)
    : action_(ConstantConfig::schema.read(params, "constant").action) {
  if (action_.size() != action.size())
    throw sdk::invalid_argument("constant: 'action' has " + std::to_string(action_.size()) +
                                " numbers; the action space needs " +
                                std::to_string(action.size()));
  if (!action.contains(action_))
    throw sdk::invalid_argument("constant: 'action' lies outside the action space");
}

void ConstantAgent::act(std::span<const double>, bool, std::span<double> action) {
  std::copy(action_.begin(), action_.end(), action.begin());
}

}  // namespace rl::baselines
