// Flaw: from the third step on, the observation leaves its box [0, 1]^2.
// Otherwise conforming.
#include <rl/sdk.hpp>

namespace {

class ObsOutside : public rl::sdk::Env {
 public:
  ObsOutside(const rl::sdk::Params&, const rl::sdk::Host&) {}
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::box(2, 0.0, 1.0); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::box(1, -1.0, 1.0); }
  void reset(uint64_t seed, std::span<double> observation) override {
    rng_.reseed(seed);
    t_ = 0;
    observation[0] = rng_.uniform();
    observation[1] = 0.0;
  }
  rl::sdk::StepResult step(std::span<const double> action, std::span<double> observation) override {
    ++t_;
    observation[0] = rng_.uniform();
    observation[1] = t_ >= 3 ? 1.5 : 0.5;  // the flaw: 1.5 lies outside [0, 1]
    return {action[0], t_ >= 10, false};
  }
  void episode_metrics(std::vector<rl::sdk::Metric>& out) const override {
    out.push_back({"success", t_ >= 10 ? 1.0 : 0.0});
  }

 private:
  rl::sdk::Rng rng_;
  int t_ = 0;
};

constexpr auto kDescriptor = rl::sdk::env_descriptor("obs_outside", "Observation outside", "1.0.0",
                                                     "Test plugin: observations leave their box.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<ObsOutside>(&kDescriptor))
