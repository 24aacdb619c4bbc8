// rl/host/spaces.hpp — checking and describing the spaces plugins report.
#pragma once

#include <rl/plugin.h>

#include <string>

namespace rl::host {

// Checks a space reported by a plugin; throws PluginError when malformed.
void validate_space(const rl_space_t& space, const std::string& who, const char* which);
// "discrete(4)" or "box[2] in [-1, 1]".
std::string describe_space(const rl_space_t& space);
// Membership is plugin.h's rl_space_contains, the one definition.

}  // namespace rl::host
