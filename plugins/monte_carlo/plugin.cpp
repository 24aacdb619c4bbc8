// Exports the `monte_carlo` agent.
#include "config.hpp"
#include "monte_carlo.hpp"

namespace {

const auto kMonteCarlo = rl::sdk::agent_descriptor<rl::mc::Config::schema>(
    "monte_carlo", "Monte Carlo control", "1.0.0",
    "On-policy first-visit (or every-visit) MC control with ε-soft policies (S&B 5.4).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::mc::MonteCarlo>(&kMonteCarlo))
