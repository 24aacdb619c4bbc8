// Flaw: reset never returns. The checker's timeout must end the check.
#include <unistd.h>

#include <rl/sdk.hpp>

namespace {

class HangReset : public rl::sdk::Env {
 public:
  HangReset(const rl::sdk::Params&, const rl::sdk::Host&) {}
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::discrete(2); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t, std::span<double>) override {
    for (;;) pause();  // the flaw
  }
  rl::sdk::StepResult step(std::span<const double>, std::span<double> observation) override {
    observation[0] = 0.0;
    return {0.0, true, false};
  }
};

constexpr auto kDescriptor = rl::sdk::env_descriptor("hang_reset", "Hang in reset", "1.0.0",
                                                     "Test plugin: reset never returns.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<HangReset>(&kDescriptor))
