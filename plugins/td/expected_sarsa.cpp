#include "expected_sarsa.hpp"

namespace rl::td {

ExpectedSarsa::ExpectedSarsa(const sdk::Params& params, const sdk::Space& observation,
                             const sdk::Space& action, const sdk::Host& host, uint64_t seed)
    : ControlAgent("expected_sarsa", "mean_abs_td_error",
                   Config::schema.read(params, "expected_sarsa"), host, observation, action, seed) {
}

}  // namespace rl::td
