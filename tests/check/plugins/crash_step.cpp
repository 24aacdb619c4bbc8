// Flaw: step calls abort() on its third call (a plugin must report errors as
// statuses, never exit or abort). The checker must survive and say so.
#include <cstdlib>
#include <rl/sdk.hpp>

namespace {

class CrashStep : public rl::sdk::Env {
 public:
  CrashStep(const rl::sdk::Params&, const rl::sdk::Host&) {}
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::discrete(2); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t, std::span<double> observation) override { observation[0] = 0.0; }
  rl::sdk::StepResult step(std::span<const double>, std::span<double> observation) override {
    if (++steps_ == 3) std::abort();  // the flaw
    observation[0] = 0.0;
    return {0.0, false, false};
  }
  void episode_metrics(std::vector<rl::sdk::Metric>& out) const override {
    out.push_back({"success", 0.0});
  }

 private:
  int steps_ = 0;
};

constexpr auto kDescriptor = rl::sdk::env_descriptor("crash_step", "Crash in step", "1.0.0",
                                                     "Test plugin: aborts inside step.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<CrashStep>(&kDescriptor))
