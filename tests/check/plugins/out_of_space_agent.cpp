// Flaw: every action lies just outside the action space (index n for a
// discrete space, high + 1 for a box). Otherwise conforming.
#include <rl/sdk.hpp>

namespace {

class OutOfSpace : public rl::sdk::Agent {
 public:
  OutOfSpace(const rl::sdk::Params&, const rl::sdk::Space&, const rl::sdk::Space& action,
             const rl::sdk::Host&, uint64_t)
      : action_(action) {}
  void act(std::span<const double>, bool, std::span<double> action) override {
    for (size_t i = 0; i < action.size(); ++i)
      action[i] = action_.is_discrete() ? static_cast<double>(action_.n())  // the flaw
                                        : action_.high()[i] + 1.0;          // the flaw
  }

 private:
  rl::sdk::Space action_;
};

constexpr auto kDescriptor = rl::sdk::agent_descriptor(
    "out_of_space", "Out of space", "1.0.0", "Test plugin: actions outside the action space.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<OutOfSpace>(&kDescriptor))
