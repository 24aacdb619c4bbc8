// The hyper-parameters of the baseline agents, each declared once.
#pragma once

#include <rl/sdk.hpp>
#include <vector>

namespace rl::baselines {

// `random` takes no parameters.
struct RandomConfig {
  static constexpr auto schema = sdk::schema<RandomConfig>();
};

// `constant`.
struct ConstantConfig {
  std::vector<double> action;  // one number (discrete) or one per dimension (box)

  static constexpr auto schema = sdk::schema<ConstantConfig>(
      sdk::param("action", &ConstantConfig::action, {0.0})
          .doc("The action taken at every step: one number for a discrete space, one per "
               "dimension for a box."));
};

}  // namespace rl::baselines
