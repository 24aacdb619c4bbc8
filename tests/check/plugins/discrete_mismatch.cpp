// Flaw: the integer fast path (RL_EXT_ENV_DISCRETE, RL_EXT_AGENT_DISCRETE)
// disagrees with the double-valued calls: the environment's integer step pays
// a different reward, the agent's integer act picks the other action.
// Otherwise conforming: a random walk on 0..9 and an agent that alternates.
#include <rl/sdk.hpp>

namespace {

class Walk : public rl::sdk::Env, public rl::sdk::DiscreteEnv {
 public:
  Walk(const rl::sdk::Params&, const rl::sdk::Host&) {}
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::discrete(10); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t seed, std::span<double> observation) override {
    rng_.reseed(seed);
    x_ = 5;
    observation[0] = static_cast<double>(x_);
  }
  rl::sdk::StepResult step(std::span<const double> action, std::span<double> observation) override {
    const rl::sdk::StepResult r = move(action[0] == 1.0);
    observation[0] = static_cast<double>(x_);
    return r;
  }
  rl::sdk::StepResult step_discrete(uint64_t action, uint64_t& state) override {
    rl::sdk::StepResult r = move(action == 1);
    state = x_;
    r.reward -= 0.5;  // the flaw
    return r;
  }
  void episode_metrics(std::vector<rl::sdk::Metric>& out) const override {
    out.push_back({"success", x_ == 9 ? 1.0 : 0.0});
  }

 private:
  rl::sdk::StepResult move(bool right_intended) {
    const bool right = rng_.uniform() < (right_intended ? 0.8 : 0.2);
    x_ += right ? 1 : -1;
    return {x_ == 9 ? 1.0 : 0.0, x_ == 0 || x_ == 9, false};
  }
  rl::sdk::Rng rng_;
  uint64_t x_ = 5;
};

class Alternate : public rl::sdk::Agent, public rl::sdk::DiscreteAgent {
 public:
  Alternate(const rl::sdk::Params&, const rl::sdk::Space& observation, const rl::sdk::Space& action,
            const rl::sdk::Host&, uint64_t) {
    if (!observation.is_discrete() || !action.is_discrete())
      throw rl::sdk::invalid_argument("discrete spaces only");
    n_ = action.n();
  }
  void act(std::span<const double> observation, bool, std::span<double> action) override {
    action[0] = static_cast<double>(static_cast<uint64_t>(observation[0]) % n_);
  }
  uint64_t act_discrete(uint64_t state, bool) override { return (state + 1) % n_; }  // the flaw

 private:
  uint64_t n_ = 1;
};

constexpr auto kEnv = rl::sdk::env_descriptor("discrete_env", "Discrete mismatch (env)", "1.0.0",
                                              "Test plugin: integer steps pay another reward.");
constexpr auto kAgent =
    rl::sdk::agent_descriptor("discrete_agent", "Discrete mismatch (agent)", "1.0.0",
                              "Test plugin: integer act picks another action.");

}  // namespace

RL_SDK_EXPORT(rl::sdk::env_plugin<Walk>(&kEnv), rl::sdk::agent_plugin<Alternate>(&kAgent))
