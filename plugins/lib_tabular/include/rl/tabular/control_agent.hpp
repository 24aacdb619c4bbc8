// What the tabular control agents share: q, the ε-greedy policy derived from
// it, ε's schedule, the step size, the generator, checkpoints, metrics and
// the tabular value view. Each algorithm derives from it and writes its own
// update in `observe` (TD) or `end_episode` (Monte Carlo).
#pragma once

#include <cmath>
#include <cstdint>
#include <rl/sdk.hpp>
#include <rl/tabular/control_params.hpp>
#include <rl/tabular/epsilon_greedy.hpp>
#include <rl/tabular/q_table.hpp>
#include <rl/tabular/spaces.hpp>
#include <rl/tabular/step_size.hpp>
#include <span>
#include <string>
#include <vector>

namespace rl::tabular {

class ControlAgent : public sdk::Agent,
                     public sdk::DiscreteAgent,
                     public sdk::Checkpointable,
                     public sdk::TrainingMetrics,
                     public sdk::TabularValues {
 public:
  // `id` names the agent in errors and checkpoints; `error_metric` names the
  // mean |target − q| over the last training episode's updates. `params`
  // come from the agent's schema; their cross-checks run here (warnings go
  // to `host`).
  ControlAgent(const char* id, const char* error_metric, const ControlParams& params,
               const sdk::Host& host, const sdk::Space& observation, const sdk::Space& action,
               uint64_t seed);

  // Training episodes advance ε's schedule (k = training episodes begun before).
  void begin_episode(bool training) override;
  // The double-valued calls are the discrete ones with the state converted;
  // each algorithm writes act_discrete (if not the base's) and observe_discrete.
  void act(std::span<const double> observation, bool explore, std::span<double> action) final {
    action[0] = static_cast<double>(act_discrete(state_of(observation), explore));
  }
  void observe(const sdk::Transition& t) final {
    // The action is the one act chose (a_), which the host reports back.
    observe_discrete({a_, t.reward, state_of(t.next_observation), t.terminated, t.truncated});
  }
  // ε-greedy when exploring, greedy otherwise (ties: lowest index).
  uint64_t act_discrete(uint64_t s, bool explore) override {
    return remember(s, choose(s, explore));
  }
  void end_episode(rl_episode_end_t reason) override;

  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;
  // epsilon, <error_metric>, episodes.
  void training_metrics(std::vector<sdk::Metric>& out) const override;
  std::vector<double> state_values() const override;     // max_a q(s, a)
  std::vector<int64_t> greedy_actions() const override;  // argmax_a q(s, a)

  const QTable& q() const { return q_; }
  double epsilon() const { return epsilon_; }
  const ControlParams& params() const { return params_; }

 protected:
  uint64_t state_of(std::span<const double> observation) const {
    return state_index(observation, q_.states());
  }
  // The action the policy takes in s: ε-greedy when exploring, else greedy.
  uint64_t choose(uint64_t s, bool explore) {
    return explore ? epsilon_greedy(q_, s, epsilon_, rng_) : q_.greedy(s);
  }
  // Remembers S_t, A_t for the transition that `observe` will report; returns A_t.
  uint64_t remember(uint64_t s, uint64_t a) {
    s_ = s;
    a_ = a;
    return a;
  }
  bool training() const { return training_; }
  void record_error(double error) {
    error_sum_ += std::abs(error);
    ++error_count_;
  }

  const char* id_;
  ControlParams params_;
  const double gamma_;
  QTable q_;
  StepSize alpha_;
  sdk::Rng rng_;
  double epsilon_;
  uint64_t s_ = 0, a_ = 0;  // the last state and action chosen by act

 private:
  const char* error_metric_;
  uint64_t episodes_ = 0;  // training episodes begun
  bool training_ = false;
  double error_sum_ = 0.0;
  uint64_t error_count_ = 0;
  double last_mean_abs_error_ = 0.0;
};

}  // namespace rl::tabular
