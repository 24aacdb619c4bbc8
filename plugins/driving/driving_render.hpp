// The picture of an episode (cairo): on the left the car's path on the road
// between its lane edges, seen from above; on the right the errors and the
// actions over time.
#pragma once

#include <string>
#include <vector>

#include "driving_config.hpp"

namespace rl::driving {

struct Sample;

// The PNG file's bytes.
std::string draw_episode_png(const std::vector<Sample>& trajectory, const DrivingConfig& config);

}  // namespace rl::driving
