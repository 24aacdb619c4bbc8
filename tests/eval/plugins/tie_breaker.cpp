// A random agent with a state extension whose greedy actions draw from its
// generator too (as greedy policies that break ties at random do: here every
// action ties). Its evaluation episodes change its generator, so a run whose
// periodic evaluations did not put the agent's state back would train
// differently (tests/eval).
#include <rl/sdk.hpp>

namespace {

class TieBreaker : public rl::sdk::Agent, public rl::sdk::Checkpointable {
 public:
  TieBreaker(const rl::sdk::Params&, const rl::sdk::Space&, const rl::sdk::Space& action,
             const rl::sdk::Host&, uint64_t seed)
      : n_(action.is_discrete() ? action.n() : 0), rng_(seed) {
    if (n_ == 0) throw rl::sdk::invalid_argument("tie_breaker: needs a discrete action space");
  }
  void act(std::span<const double>, bool, std::span<double> action) override {
    action[0] = static_cast<double>(rng_.below(n_));
  }
  void save(rl::sdk::ByteWriter& out) const override { out.rng(rng_); }
  void load(rl::sdk::ByteReader& in) override { in.rng(rng_); }

 private:
  uint64_t n_;
  rl::sdk::Rng rng_;
};

constexpr auto kDescriptor = rl::sdk::agent_descriptor(
    "tie_breaker", "Tie breaker", "1.0.0",
    "Test plugin: uniform actions drawn from its generator, in evaluation too.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<TieBreaker>(&kDescriptor))
