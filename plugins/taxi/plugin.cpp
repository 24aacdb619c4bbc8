// Exports the `taxi` environment (no parameters: Gymnasium's Taxi-v3 has none).
#include "taxi_env.hpp"

namespace {

constexpr auto kTaxi = rl::sdk::env_descriptor(
    "taxi", "Taxi-v3", "1.0.0",
    "Gymnasium's Taxi-v3 (Dietterich 2000): 500 states, 6 actions, -1 per step, +20 for the "
    "delivery, -10 for an illegal pickup or drop-off; tabular model and ANSI render.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::taxi::Taxi>(&kTaxi))
