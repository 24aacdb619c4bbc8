// Flaws in the descriptor only: a version that is not semver and four
// broken parameter specs. The agent itself (always action 0) conforms.
#include <rl/sdk.hpp>

namespace {

class FirstAction : public rl::sdk::Agent {
 public:
  FirstAction(const rl::sdk::Params&, const rl::sdk::Space&, const rl::sdk::Space& action,
              const rl::sdk::Host&, uint64_t) {
    if (!action.is_discrete())
      throw rl::sdk::invalid_argument("bad_schema: needs a discrete action space");
  }
  void act(std::span<const double>, bool, std::span<double> action) override { action[0] = 0.0; }
};

constexpr const char* kModes[] = {"slow", "exact", nullptr};

constexpr rl_param_spec_t kParams[] = {
    // default outside its bounds
    {"alpha", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "1.5", nullptr,
     "Step size."},
    // default not among the choices
    {"mode", RL_PARAM_STRING, 0, 0, 0, "\"fast\"", kModes, "How to run."},
    // name not lower_snake_case
    {"Gamma", RL_PARAM_REAL, 0, 0, 0, "0.9", nullptr, "Discount."},
    // required, yet with a default
    {"steps", RL_PARAM_INT, RL_PARAM_REQUIRED, 0, 0, "10", nullptr, "Steps."},
    // a sound spec, for contrast
    {"epsilon", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.1", nullptr,
     "Exploration rate."},
};

constexpr auto kDescriptor = rl::sdk::agent_descriptor(
    "bad_schema", "Bad schema", "1.0", "Test plugin: a broken parameter schema.", kParams);

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<FirstAction>(&kDescriptor))
