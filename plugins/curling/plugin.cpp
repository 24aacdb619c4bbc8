// Exports the environment `curling`: one throw per episode on a
// curling sheet, simulated by Box2D 2.4 or ODE 0.16.
#include "curling_env.hpp"

namespace {

const auto kCurling = rl::sdk::env_descriptor<rl::curling::CurlingConfig::schema>(
    "curling", "Curling", "1.0.0",
    "One throw onto a curling sheet (fcv1 ice, curl, collisions; Box2D or ODE), scored by "
    "where the stone rests.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::curling::CurlingEnv>(&kCurling))
