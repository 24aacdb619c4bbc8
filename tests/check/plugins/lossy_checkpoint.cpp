// Flaw: the checkpoint holds the action counts but not the generator, so a
// loaded copy (created with another seed) draws different actions.
// Otherwise a conforming random agent.
#include <rl/sdk.hpp>

namespace {

class LossyCheckpoint : public rl::sdk::Agent, public rl::sdk::Checkpointable {
 public:
  LossyCheckpoint(const rl::sdk::Params&, const rl::sdk::Space&, const rl::sdk::Space& action,
                  const rl::sdk::Host&, uint64_t seed)
      : counts_(action.is_discrete() ? action.n() : 0), rng_(seed) {
    if (counts_.empty())
      throw rl::sdk::invalid_argument("lossy_checkpoint: needs a discrete action space");
  }
  void act(std::span<const double>, bool, std::span<double> action) override {
    const uint64_t a = rng_.below(counts_.size());
    ++counts_[a];
    action[0] = static_cast<double>(a);
  }
  void save(rl::sdk::ByteWriter& out) const override { out.vector(counts_); }  // the flaw: no rng
  void load(rl::sdk::ByteReader& in) override {
    in.vector(counts_, static_cast<int64_t>(counts_.size()));
  }

 private:
  std::vector<uint64_t> counts_;
  rl::sdk::Rng rng_;
};

constexpr auto kDescriptor =
    rl::sdk::agent_descriptor("lossy_checkpoint", "Lossy checkpoint", "1.0.0",
                              "Test plugin: the checkpoint forgets the generator.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<LossyCheckpoint>(&kDescriptor))
