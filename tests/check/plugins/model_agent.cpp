// A conforming agent that plans with the environment's model through the
// host (and refuses a host without one, UNSUPPORTED): it acts greedily on
// the one-step expected reward of each action, and checkpoints its table.
#include <rl/sdk.hpp>

namespace {

class OneStepGreedy : public rl::sdk::Agent,
                      public rl::sdk::Checkpointable,
                      public rl::sdk::TrainingMetrics {
 public:
  OneStepGreedy(const rl::sdk::Params&, const rl::sdk::Space& observation,
                const rl::sdk::Space& action, const rl::sdk::Host& host, uint64_t) {
    const auto mdp = rl::sdk::TabularMdp::read(host);  // UNSUPPORTED without a model
    if (!observation.is_discrete() || !action.is_discrete() || mdp.states != observation.n() ||
        mdp.actions != action.n())
      throw rl::sdk::invalid_argument("model_agent: the spaces must match the model");
    greedy_.resize(mdp.states);
    for (uint64_t s = 0; s < mdp.states; ++s) {
      double best = -1e300;
      for (uint64_t a = 0; a < mdp.actions; ++a) {
        double r = 0.0;  // E[R | s, a]
        for (const auto& o : mdp.at(s, a)) r += o.probability * o.reward;
        if (r > best) best = r, greedy_[s] = static_cast<int64_t>(a);
      }
    }
  }
  void act(std::span<const double> observation, bool, std::span<double> action) override {
    action[0] = static_cast<double>(greedy_[static_cast<size_t>(observation[0])]);
    ++acts_;
  }
  void save(rl::sdk::ByteWriter& out) const override {
    out.vector(greedy_);
    out.pod(acts_);
  }
  void load(rl::sdk::ByteReader& in) override {
    in.vector(greedy_, static_cast<int64_t>(greedy_.size()));
    in.pod(acts_);
  }
  void training_metrics(std::vector<rl::sdk::Metric>& out) const override {
    out.push_back({"acts", static_cast<double>(acts_)});
  }

 private:
  std::vector<int64_t> greedy_;
  uint64_t acts_ = 0;
};

constexpr auto kDescriptor = rl::sdk::agent_descriptor(
    "model_agent", "One-step greedy", "1.0.0", "Test plugin: plans with the host's env model.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<OneStepGreedy>(&kDescriptor))
