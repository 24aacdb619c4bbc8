// Exports the environment `pendulum`.
#include "pendulum.hpp"

namespace {

const auto kPendulum = rl::sdk::env_descriptor<rl::pendulum::Config::schema>(
    "pendulum", "Pendulum-v1", "1.0.0",
    "Gymnasium's Pendulum-v1: swing a torque-limited pendulum up and hold it upright.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::pendulum::Pendulum>(&kPendulum))
