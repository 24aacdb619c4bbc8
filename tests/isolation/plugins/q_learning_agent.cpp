// iso_good: a well-behaved tabular Q-learning agent (S&B section 6.5) used as
// the "next submission" in the isolation tests and in the benchmark; it has
// checkpoints and training metrics, to test them across the boundary.
#include <rl/sdk.hpp>
#include <vector>

namespace {

class QLearning : public rl::sdk::Agent,
                  public rl::sdk::Checkpointable,
                  public rl::sdk::TrainingMetrics {
 public:
  QLearning(const rl::sdk::Params& p, const rl::sdk::Space& obs, const rl::sdk::Space& act,
            const rl::sdk::Host&, uint64_t seed)
      : alpha_(p.real("alpha")),
        gamma_(p.real("gamma")),
        epsilon_(p.real("epsilon")),
        actions_(act.n()),
        q_(obs.n() * act.n(), 0.0),
        rng_(seed) {
    if (!obs.is_discrete() || !act.is_discrete())
      throw rl::sdk::invalid_argument("iso_good needs discrete observation and action spaces");
  }
  void act(std::span<const double> observation, bool explore, std::span<double> action) override {
    const auto s = static_cast<uint64_t>(observation[0]);
    action[0] = static_cast<double>(explore && rng_.uniform() < epsilon_ ? rng_.below(actions_)
                                                                         : greedy(s));
    state_ = s;
  }
  void observe(const rl::sdk::Transition& t) override {
    const auto a = static_cast<uint64_t>(t.action[0]);
    const auto s1 = static_cast<uint64_t>(t.next_observation[0]);
    // Q(S,A) += alpha [R + gamma max_a Q(S',a) - Q(S,A)]   (S&B eq. 6.8)
    const double target = t.reward + (t.terminated ? 0.0 : gamma_ * q_[s1 * actions_ + greedy(s1)]);
    double& q = q_[state_ * actions_ + a];
    td_error_ = target - q;
    q += alpha_ * td_error_;
  }
  void save(rl::sdk::ByteWriter& out) const override {
    out.vector(q_);
    out.rng(rng_);
  }
  void load(rl::sdk::ByteReader& in) override {
    in.vector(q_, static_cast<int64_t>(q_.size()));
    in.rng(rng_);
  }
  void training_metrics(std::vector<rl::sdk::Metric>& out) const override {
    out.push_back({"epsilon", epsilon_});
    out.push_back({"td_error", td_error_});
  }

 private:
  uint64_t greedy(uint64_t s) const {
    uint64_t best = 0;
    for (uint64_t a = 1; a < actions_; ++a)
      if (q_[s * actions_ + a] > q_[s * actions_ + best]) best = a;
    return best;
  }
  double alpha_, gamma_, epsilon_;
  uint64_t actions_;
  std::vector<double> q_;
  rl::sdk::Rng rng_;
  uint64_t state_ = 0;
  double td_error_ = 0;
};

constexpr rl_param_spec_t kParams[] = {
    {"alpha", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.5", nullptr,
     "Step size."},
    {"gamma", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.9", nullptr,
     "Discount."},
    {"epsilon", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.1", nullptr,
     "Probability of a random action while exploring."},
};
constexpr auto kDesc = rl::sdk::agent_descriptor(
    "q_learning", "Q-learning", "1.0.0", "Tabular Q-learning for the isolation tests.", kParams);

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<QLearning>(&kDesc))
