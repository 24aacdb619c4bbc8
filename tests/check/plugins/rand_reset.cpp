// Flaw: reset draws its start from the C library's global generator
// (std::rand) instead of an rl::sdk::Rng seeded by reset(seed), so the same
// seed gives a different episode. Otherwise conforming.
#include <cstdlib>
#include <rl/sdk.hpp>

namespace {

class RandReset : public rl::sdk::Env {
 public:
  RandReset(const rl::sdk::Params&, const rl::sdk::Host&) {}
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::box(1, 0.0, 1.0); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t, std::span<double> observation) override {
    x_ = std::rand() / (RAND_MAX + 1.0);  // the flaw
    t_ = 0;
    observation[0] = x_;
  }
  rl::sdk::StepResult step(std::span<const double>, std::span<double> observation) override {
    observation[0] = x_;
    return {0.0, ++t_ >= 10, false};
  }
  void episode_metrics(std::vector<rl::sdk::Metric>& out) const override {
    out.push_back({"success", 0.0});
  }

 private:
  double x_ = 0.0;
  int t_ = 0;
};

constexpr auto kDescriptor = rl::sdk::env_descriptor("rand_reset", "Reset from rand()", "1.0.0",
                                                     "Test plugin: reset ignores its seed.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<RandReset>(&kDescriptor))
