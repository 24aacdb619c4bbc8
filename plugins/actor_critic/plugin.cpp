// Exports the agent `actor_critic`.
#include "actor_critic.hpp"

namespace {

const auto kActorCritic = rl::sdk::agent_descriptor<rl::pg::ActorCriticConfig::schema>(
    "actor_critic", "One-step actor-critic", "1.0.0",
    "Online actor-critic: stochastic or deterministic policy with a V or Q critic (S&B 13.5, "
    "DPG).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<rl::pg::ActorCritic>(&kActorCritic))
