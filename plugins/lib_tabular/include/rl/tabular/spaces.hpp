// Tabular agents need discrete observations (states) and discrete actions.
#pragma once

#include <cstdint>
#include <rl/sdk.hpp>
#include <span>
#include <string>

namespace rl::tabular {

// "discrete(5)" or "box of shape [2, 3]", for error messages.
std::string describe(const sdk::Space& space);

// Throws rl::sdk::invalid_argument naming `agent` and the offending space
// unless both spaces are discrete.
void require_discrete(const char* agent, const sdk::Space& observation, const sdk::Space& action);

// The state index held by a discrete observation; throws if it is not in
// [0, states).
[[noreturn]] void throw_not_a_state(double observation, uint64_t states);

inline uint64_t state_index(std::span<const double> observation, uint64_t states) {
  const double x = observation[0];
  if (!(x >= 0.0 && x < static_cast<double>(states))) [[unlikely]]
    throw_not_a_state(x, states);
  return static_cast<uint64_t>(x);
}

}  // namespace rl::tabular
