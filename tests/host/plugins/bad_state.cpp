// An environment on discrete(4) whose integer step (RL_EXT_ENV_DISCRETE)
// reports the state 4, outside its observation space, after a few steps.
#include <rl/sdk.hpp>

namespace {

class BadState : public rl::sdk::Env, public rl::sdk::DiscreteEnv {
 public:
  BadState(const rl::sdk::Params&, const rl::sdk::Host&) {}
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::discrete(4); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t, std::span<double> observation) override {
    steps_ = 0;
    observation[0] = 0.0;
  }
  rl::sdk::StepResult step(std::span<const double> action, std::span<double> observation) override {
    uint64_t state = 0;
    const rl::sdk::StepResult r = step_discrete(static_cast<uint64_t>(action[0]), state);
    observation[0] = static_cast<double>(state);
    return r;
  }
  rl::sdk::StepResult step_discrete(uint64_t, uint64_t& state) override {
    state = ++steps_ < 3 ? 1 : 4;  // 4 is one past the last state
    return {0.0, false, false};
  }
  void episode_metrics(std::vector<rl::sdk::Metric>& out) const override {
    out.push_back({"success", 0.0});
  }

 private:
  uint64_t steps_ = 0;
};

constexpr auto kBad = rl::sdk::env_descriptor("bad_state", "Bad state", "1.0.0",
                                              "Reports a state outside its space.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<BadState>(&kBad))
