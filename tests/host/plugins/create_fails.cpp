// An environment whose create always fails with RL_STATUS_INTERNAL (a
// std::runtime_error through the SDK): a plugin failure, not a bad scenario.
#include <rl/sdk.hpp>
#include <stdexcept>

namespace {

class CreateFails : public rl::sdk::Env {
 public:
  CreateFails(const rl::sdk::Params&, const rl::sdk::Host&) {
    throw std::runtime_error("create_fails: the disk is full");
  }
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::discrete(2); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t, std::span<double> observation) override { observation[0] = 0.0; }
  rl::sdk::StepResult step(std::span<const double>, std::span<double> observation) override {
    observation[0] = 0.0;
    return {0.0, true, false};
  }
};

constexpr auto kFails = rl::sdk::env_descriptor("create_fails", "Create fails", "1.0.0",
                                                "Its create always fails (internal).");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<CreateFails>(&kFails))
