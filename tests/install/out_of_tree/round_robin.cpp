// An agent that cycles through a discrete action space: 0, 1, ..., n-1, 0, ...
#include <rl/sdk.hpp>

namespace {

class RoundRobin : public rl::sdk::Agent {
 public:
  RoundRobin(const rl::sdk::Params& params, const rl::sdk::Space&, const rl::sdk::Space& action,
             const rl::sdk::Host&, uint64_t)
      : n_(action.n()), next_(static_cast<uint64_t>(params.integer("first")) % action.n()) {
    if (!action.is_discrete())
      throw rl::sdk::invalid_argument("round_robin: needs discrete actions");
  }
  void act(std::span<const double>, bool, std::span<double> action) override {
    action[0] = static_cast<double>(next_);
    next_ = (next_ + 1) % n_;
  }

 private:
  uint64_t n_, next_;
};

constexpr rl_param_spec_t kParams[] = {
    {"first", RL_PARAM_INT, RL_PARAM_HAS_MIN, 0, 0, "0", nullptr, "The first action."},
};
constexpr auto kRoundRobin = rl::sdk::agent_descriptor(
    "round_robin", "Round robin", "1.0.0", "Cycles through the discrete actions.", kParams);

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<RoundRobin>(&kRoundRobin))
