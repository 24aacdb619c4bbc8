// Exports the planning agent `dyna_q` (S&B chapter 8).
#include "dyna_q.hpp"

namespace {

const auto kDynaQ = rl::sdk::agent_descriptor<rl::dyna::Config::schema>(
    "dyna_q", "Dyna-Q", "1.0.0",
    "Q-learning plus n planning updates per step from a deterministic model of the transitions "
    "seen (S&B 8.2).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::dyna::DynaQ>(&kDynaQ))
