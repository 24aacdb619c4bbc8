// Flaw: the episode metrics change names once the episode has begun, and
// none of them is "success". Otherwise conforming.
#include <rl/sdk.hpp>

namespace {

class ShiftingMetrics : public rl::sdk::Env {
 public:
  ShiftingMetrics(const rl::sdk::Params&, const rl::sdk::Host&) {}
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::discrete(4); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t, std::span<double> observation) override {
    t_ = 0;
    observation[0] = 0.0;
  }
  rl::sdk::StepResult step(std::span<const double>, std::span<double> observation) override {
    ++t_;
    observation[0] = static_cast<double>(t_);
    return {0.0, t_ == 3, false};
  }
  void episode_metrics(std::vector<rl::sdk::Metric>& out) const override {
    out.push_back({"steps", static_cast<double>(t_)});
    if (t_ > 0) out.push_back({"moved", 1.0});  // the flaw: a name that comes and goes
  }

 private:
  int t_ = 0;
};

constexpr auto kDescriptor = rl::sdk::env_descriptor("shifting_metrics", "Shifting metrics",
                                                     "1.0.0", "Test plugin: metric names change.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<ShiftingMetrics>(&kDescriptor))
