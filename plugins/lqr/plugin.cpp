// Exports the `lqr` agent.
#include "lqr_agent.hpp"

namespace {

const auto kLqr = rl::sdk::agent_descriptor<rl::lqr::Config::schema>(
    "lqr", "LQR lane keeping", "1.0.0",
    "Discrete-time LQR around steady-state cornering for the driving environment (takes the "
    "same vehicle parameters).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::lqr::LqrAgent>(&kLqr))
