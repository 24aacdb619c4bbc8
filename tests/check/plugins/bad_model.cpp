// Flaw: the tabular model's probabilities of (s, a) sum to 0.9 for action 1.
// Otherwise conforming: a 3-state chain, 2 actions (stay, advance).
#include <rl/sdk.hpp>

namespace {

class BadModel : public rl::sdk::Env, public rl::sdk::TabularModel {
 public:
  BadModel(const rl::sdk::Params&, const rl::sdk::Host&) {}
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::discrete(3); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t, std::span<double> observation) override {
    s_ = 0;
    observation[0] = 0.0;
  }
  rl::sdk::StepResult step(std::span<const double> action, std::span<double> observation) override {
    if (action[0] == 1.0) ++s_;
    observation[0] = static_cast<double>(s_);
    return {s_ == 2 ? 1.0 : 0.0, s_ == 2, false};
  }
  void episode_metrics(std::vector<rl::sdk::Metric>& out) const override {
    out.push_back({"success", s_ == 2 ? 1.0 : 0.0});
  }
  uint64_t model_states() const override { return 3; }
  uint64_t model_actions() const override { return 2; }
  void model_outcomes(uint64_t s, uint64_t a, std::vector<rl_model_outcome_t>& out) const override {
    if (s == 2) {
      out.push_back({1.0, 2, 0.0, 1, {}});
      return;
    }
    if (a == 0) {
      out.push_back({1.0, s, 0.0, 0, {}});
      return;
    }
    const uint64_t next = s + 1;
    out.push_back(
        {0.9, next, next == 2 ? 1.0 : 0.0, static_cast<uint8_t>(next == 2), {}});  // the flaw: 0.9
  }

 private:
  uint64_t s_ = 0;
};

constexpr auto kDescriptor = rl::sdk::env_descriptor(
    "bad_model", "Bad model", "1.0.0", "Test plugin: model probabilities do not sum to 1.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<BadModel>(&kDescriptor))
