// Exports the environment `mountain_car`.
#include "mountain_car.hpp"

namespace {

const auto kMountainCar = rl::sdk::env_descriptor<rl::mountain_car::Config::schema>(
    "mountain_car", "MountainCar-v0", "1.0.0",
    "Gymnasium's MountainCar-v0: drive an underpowered car up a hill by rocking it; actions "
    "0 push left, 1 none, 2 push right; reward -1 per step.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::mountain_car::MountainCar>(&kMountainCar))
