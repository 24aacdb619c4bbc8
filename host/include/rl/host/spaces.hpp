// rl/host/spaces.hpp — checking, describing and testing membership of the
// spaces plugins report.
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <string>

namespace rl::host {

// Checks a space reported by a plugin; throws PluginError when malformed.
void validate_space(const rl_space_t& space, const std::string& who, const char* which);
// "discrete(4)" or "box[2] in [-1, 1]".
std::string describe_space(const rl_space_t& space);
bool box_contains(const rl_space_t& space, const double* value);
// True if `value` (space.size elements) lies in the space. Inline: it runs
// once per step.
inline bool space_contains(const rl_space_t& space, const double* value) {
  if (space.kind == RL_SPACE_DISCRETE) {
    const double x = value[0];
    // In range first (which also rejects NaN), then integral.
    return x >= 0.0 && x < static_cast<double>(space.n) &&
           x == static_cast<double>(static_cast<uint64_t>(x));
  }
  return box_contains(space, value);
}

}  // namespace rl::host
