// Exports the `driving` environment.
#include "driving_env.hpp"

namespace {

const auto kDriving = rl::sdk::env_descriptor<rl::driving::DrivingConfig::schema>(
    "driving", "Lane keeping on a circular road", "1.0.0",
    "A bicycle-model car with Fiala tyres keeps its lane on a circular road at the expected "
    "speed, under road-ramp and acceleration disturbances.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::driving::DrivingEnv>(&kDriving))
