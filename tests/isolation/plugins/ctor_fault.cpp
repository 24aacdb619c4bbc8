// iso_ctor_segv / iso_ctor_busy: a library whose load-time constructor
// crashes (CTOR_SEGV) or never returns (CTOR_BUSY); the agent itself is fine.
#include <rl/sdk.hpp>

namespace {
volatile unsigned long g_spin = 0;
}  // namespace

__attribute__((constructor, used)) static void iso_at_load() {
#if defined(CTOR_SEGV)
  volatile int* volatile nowhere = nullptr;  // not known to be null at compile time
  *nowhere = 1;
#elif defined(CTOR_BUSY)
  for (;;) g_spin = g_spin + 1;
#endif
}

namespace {

class Idle : public rl::sdk::Agent {
 public:
  Idle(const rl::sdk::Params&, const rl::sdk::Space&, const rl::sdk::Space&, const rl::sdk::Host&,
       uint64_t) {}
  void act(std::span<const double>, bool, std::span<double> action) override { action[0] = 0; }
};

constexpr auto kDesc = rl::sdk::agent_descriptor("idle", "Idle", "1.0.0", "Always action 0.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<Idle>(&kDesc))
