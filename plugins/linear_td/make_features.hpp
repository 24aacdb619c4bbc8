// Builds the feature family a Config names over an observation box.
#pragma once

#include <memory>
#include <rl/features/feature_vector.hpp>

#include "config.hpp"

namespace rl::linear_td {

std::unique_ptr<features::Features> make_features(const Config& config,
                                                  const sdk::Space& observation);

}  // namespace rl::linear_td
