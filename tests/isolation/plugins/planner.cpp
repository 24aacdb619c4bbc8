// iso_planner: a student's value iteration (S&B section 4.4) that first
// checks the contract of the host's environment model with the raw C calls:
// a buffer one outcome short gets RL_STATUS_BUFFER_TOO_SMALL, the count needed
// and nothing written; a state or action outside the model is an invalid
// argument. Any breach of the contract fails create with what was wrong.
#include <cmath>
#include <rl/sdk.hpp>
#include <string>
#include <vector>

namespace {

using rl::sdk::invalid_argument;

// Reads (s, a)'s outcomes, probing the BUFFER_TOO_SMALL contract on the way.
std::vector<rl_model_outcome_t> outcomes_of(const rl_host_env_model_t& m, const rl_host_t* host,
                                            uint64_t s, uint64_t a) {
  const std::string at = "state " + std::to_string(s) + ", action " + std::to_string(a) + ": ";
  rl_error_t err{};
  size_t count = 0;
  if (m.outcomes(host, s, a, nullptr, 0, &count, &err) != RL_STATUS_BUFFER_TOO_SMALL || count == 0)
    throw invalid_argument(at + "capacity 0 did not give BUFFER_TOO_SMALL and a count");
  std::vector<rl_model_outcome_t> out(count + 1);
  out[0].probability = -7;  // a sentinel that a short call must leave alone
  size_t again = 0;
  if (m.outcomes(host, s, a, out.data(), count - 1, &again, &err) != RL_STATUS_BUFFER_TOO_SMALL ||
      again != count || out[0].probability != -7)
    throw invalid_argument(at + "a buffer one short was written to, or did not report the count");
  if (m.outcomes(host, s, a, out.data(), out.size(), &again, &err) != RL_STATUS_OK ||
      again != count)
    throw invalid_argument(at + "a large enough buffer failed: " + err.message);
  out.resize(count);
  return out;
}

class Planner : public rl::sdk::Agent, public rl::sdk::TabularValues {
 public:
  Planner(const rl::sdk::Params& p, const rl::sdk::Space& obs, const rl::sdk::Space& act,
          const rl::sdk::Host& host, uint64_t)
      : gamma_(p.real("gamma")) {
    const auto* m = static_cast<const rl_host_env_model_t*>(host.extension(RL_HOST_EXT_ENV_MODEL));
    if (m == nullptr)
      throw rl::sdk::Error(RL_STATUS_UNSUPPORTED, "iso_planner: the host offers no model");
    rl_error_t err{};
    uint64_t states = 0, actions = 0;
    if (m->size(host.c(), &states, &actions, &err) != RL_STATUS_OK)
      throw invalid_argument(std::string("size failed: ") + err.message);
    if (!obs.is_discrete() || !act.is_discrete() || states != obs.n() || actions != act.n())
      throw invalid_argument("the model's size does not match the spaces");
    size_t count = 0;
    rl_model_outcome_t o{};
    if (m->outcomes(host.c(), states, 0, &o, 1, &count, &err) != RL_STATUS_INVALID_ARGUMENT ||
        m->outcomes(host.c(), 0, actions, &o, 1, &count, &err) != RL_STATUS_INVALID_ARGUMENT)
      throw invalid_argument("a state or action outside the model was not an invalid argument");
    actions_ = actions;
    model_.resize(states * actions);
    for (uint64_t s = 0; s < states; ++s)
      for (uint64_t a = 0; a < actions; ++a)
        model_[s * actions + a] = outcomes_of(*m, host.c(), s, a);
    // Value iteration, sweeping until no value changes by 1e-12.
    v_.assign(states, 0.0);
    for (double delta = 1; delta >= 1e-12;) {
      delta = 0;
      for (uint64_t s = 0; s < states; ++s) {
        const double best = q(s, greedy(s));
        delta = std::max(delta, std::fabs(best - v_[s]));
        v_[s] = best;
      }
    }
  }
  void act(std::span<const double> observation, bool, std::span<double> action) override {
    action[0] = static_cast<double>(greedy(static_cast<uint64_t>(observation[0])));
  }
  std::vector<double> state_values() const override { return v_; }
  std::vector<int64_t> greedy_actions() const override {
    std::vector<int64_t> out;
    for (uint64_t s = 0; s < v_.size(); ++s) out.push_back(static_cast<int64_t>(greedy(s)));
    return out;
  }

 private:
  double q(uint64_t s, uint64_t a) const {
    double sum = 0;
    for (const auto& o : model_[s * actions_ + a])
      sum += o.probability * (o.reward + (o.terminal ? 0.0 : gamma_ * v_[o.next_state]));
    return sum;
  }
  uint64_t greedy(uint64_t s) const {
    uint64_t best = 0;
    for (uint64_t a = 1; a < actions_; ++a)
      if (q(s, a) > q(s, best) + 1e-12) best = a;
    return best;
  }
  double gamma_;
  uint64_t actions_ = 0;
  std::vector<std::vector<rl_model_outcome_t>> model_;
  std::vector<double> v_;
};

constexpr rl_param_spec_t kParams[] = {
    {"gamma", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.9", nullptr,
     "Discount."},
};
constexpr auto kDesc = rl::sdk::agent_descriptor(
    "planner", "Planner", "1.0.0", "Value iteration on the host's model, for the isolation tests.",
    kParams);

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<Planner>(&kDesc))
