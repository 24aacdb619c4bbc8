// Exports the environment `curling`: one throw per episode on a
// curling sheet, simulated by Box2D 2.4 or ODE 0.16.
#include "curling_env.hpp"

namespace {

constexpr const char* kBackends[] = {"box2d", "ode", nullptr};
constexpr const char* kFrictions[] = {"fcv1", "constant", nullptr};
constexpr const char* kRewards[] = {"rings", "end", "distance", nullptr};
constexpr const char* kIntegrators[] = {"fast", "fixed_step", nullptr};
constexpr uint32_t kMin = RL_PARAM_HAS_MIN, kMinMax = RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX;

constexpr rl_param_spec_t kParams[] = {
    {"backend", RL_PARAM_STRING, 0, 0, 0, "\"box2d\"", kBackends,
     "Physics engine for the stone-stone contacts: Box2D 2.4 or ODE 0.16."},
    {"friction", RL_PARAM_STRING, 0, 0, 0, "\"fcv1\"", kFrictions,
     "Ice law: the speed-dependent fcv1 deceleration, or constant Coulomb friction mu g."},
    {"mu", RL_PARAM_REAL, kMinMax, 1e-4, 1.0, "0.0082", nullptr,
     "Friction coefficient of the ice when friction = \"constant\"."},
    {"curl", RL_PARAM_BOOL, 0, 0, 0, "true", nullptr, "Whether spinning stones curl."},
    {"curl_rate", RL_PARAM_REAL, kMinMax, 0.0, 1.0, "0.0082", nullptr,
     "k in the curl law: the direction turns at sign(spin) k v^-0.8 rad/s."},
    {"restitution", RL_PARAM_REAL, kMinMax, 0.0, 1.0, "1.0", nullptr,
     "Coefficient of restitution of stone-stone collisions."},
    {"noise_speed", RL_PARAM_REAL, kMinMax, 0.0, 1.0, "0.0076", nullptr,
     "Standard deviation of the Gaussian noise on the release speed, m/s."},
    {"noise_angle", RL_PARAM_REAL, kMinMax, 0.0, 0.5, "0.0018", nullptr,
     "Standard deviation of the Gaussian noise on the release angle, rad."},
    {"v_min", RL_PARAM_REAL, kMinMax, 0.1, 10.0, "1.5", nullptr,
     "Release speed for action speed = -1, m/s."},
    {"v_max", RL_PARAM_REAL, kMinMax, 0.1, 10.0, "4.0", nullptr,
     "Release speed for action speed = +1, m/s."},
    {"angle_max", RL_PARAM_REAL, kMinMax, 0.0, 0.5, "0.06", nullptr,
     "Release angle for action angle = +1 (to the thrower's right), rad."},
    {"omega_max", RL_PARAM_REAL, kMinMax, 0.0, 20.0, "1.5707963267948966", nullptr,
     "Spin for action spin = +1 (counter-clockwise seen from above), rad/s."},
    {"stones", RL_PARAM_INT, kMinMax, 0, 15, "0", nullptr,
     "Number of stones placed at random in and in front of the house at reset."},
    {"layout", RL_PARAM_REAL_LIST, 0, 0, 0, nullptr, nullptr,
     "Stones placed at reset instead of random ones: [[x, y, team], ...], team 0 the "
     "thrower's, 1 the opponent's."},
    {"reward", RL_PARAM_STRING, 0, 0, 0, "\"rings\"", kRewards,
     "Reward: the thrown stone's ring score, the end score, or minus its distance to the "
     "button."},
    {"integrator", RL_PARAM_STRING, 0, 0, 0, "\"fast\"", kIntegrators,
     "fast: free sliding integrated in long steps, the engine only near contacts; "
     "fixed_step: the engine at 1 ms throughout (the reference)."},
};

constexpr auto kCurling = rl::sdk::env_descriptor(
    "curling", "Curling", "1.0.0",
    "One throw onto a curling sheet (fcv1 ice, curl, collisions; Box2D or ODE), scored by "
    "where the stone rests.",
    kParams);

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<rl::curling::CurlingEnv>(&kCurling))
