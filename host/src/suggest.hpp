// rl/host/suggest.hpp — "did you mean" suggestions and small string helpers.
#pragma once

#include <string>
#include <vector>

namespace rl::host {

// Levenshtein distance.
size_t edit_distance(const std::string& a, const std::string& b);

// " (did you mean 'alpha'?)" for the closest candidate within a small
// distance, or "" when none is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

std::string join(const std::vector<std::string>& parts, const std::string& sep);

// For a Gymnasium id this project has ("FrozenLake-v1"): "; Gymnasium's
// FrozenLake-v1 is plugin = \"gridworld\" with ..." naming the plugin and
// its parameters; "" for any other name.
std::string gymnasium_hint(const std::string& name);

}  // namespace rl::host
