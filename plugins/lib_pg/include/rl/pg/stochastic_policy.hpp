// A parameterised stochastic policy π(a|s, θ) for the policy-gradient agents
// (REINFORCE and the stochastic actor-critics): an MLP from the observation to
// softmax preferences (discrete actions, S&B eq. 13.2) or to the mean μ(s) of
// a diagonal Gaussian with a free, state-independent log σ (box actions,
// S&B §13.7). Box samples u ~ N(μ, σ²) are clipped into the action box for the
// environment; log π is evaluated at the unclipped u.
#pragma once

#include <rl/nn/adam.hpp>
#include <rl/nn/mlp.hpp>
#include <rl/pg/optimizer.hpp>
#include <rl/sdk.hpp>
#include <span>
#include <vector>

namespace rl::pg {

using Mat = nn::Matrix<double>;
using Vec = nn::Vector<double>;

// What one gradient step on the surrogate loss reports.
struct PolicyStepStats {
  double loss = 0.0;     // −(1/n) Σ_j w_j log π(a_j|s_j) − β H̄
  double entropy = 0.0;  // H̄ = (1/n) Σ_j H(π(·|s_j))
};

class StochasticPolicy {
 public:
  // `hidden` layer widths with `activation` between them; `lr` is Adam's step
  // size; `log_std_init` the starting log σ of a box policy (ignored for
  // discrete actions). Weights are drawn from `rng`.
  StochasticPolicy(const sdk::Space& observation, const sdk::Space& action,
                   const std::vector<int>& hidden, nn::Activation activation, double lr,
                   StepRule rule, double log_std_init, sdk::Rng& rng);

  bool discrete() const { return discrete_; }
  int observation_size() const { return net_.inputs(); }
  // Rows of a raw action: 1 (the index) for discrete, d for a box.
  int raw_size() const { return discrete_ ? 1 : net_.outputs(); }

  // Chooses an action for one observation: a sample when `explore`, else the
  // most probable action (discrete) or the mean (box). `raw` receives what
  // log π is evaluated at (index or unclipped u), `action` the env's action.
  void act(std::span<const double> observation, bool explore, sdk::Rng& rng, std::span<double> raw,
           std::span<double> action);

  // π(·|s) of one observation (discrete only), valid until the next call.
  const Vec& probabilities(std::span<const double> observation);

  // One Adam step on L(θ) = −(1/n) Σ_j w_j log π(a_j|s_j, θ) − β (1/n) Σ_j H(π(·|s_j)),
  // whose gradient is the policy-gradient estimate −(1/n) Σ_j w_j ∇ log π(a_j|s_j)
  // (S&B eq. 13.8) plus the entropy bonus β. states: observation × n;
  // raw: raw_size × n; weights: n.
  PolicyStepStats update(const nn::MatrixIn<double>& states, const nn::MatrixIn<double>& raw,
                         std::span<const double> weights, double entropy_coef);

  const Vec& log_std() const { return log_std_; }
  // ∂L/∂log σ of the last update (box only); the network's is network().gradients().
  const Vec& log_std_gradient() const { return log_std_grad_; }
  nn::Mlp<double>& network() { return net_; }
  const nn::Mlp<double>& network() const { return net_; }

  void save(sdk::ByteWriter& out) const;
  void load(sdk::ByteReader& in);

 private:
  bool discrete_;
  nn::Mlp<double> net_;
  Optimizer opt_;
  Vec log_std_, log_std_grad_;
  Optimizer log_std_opt_;
  Vec low_, high_;
  Vec probs_one_;
  Mat probs_, dz_, grad_part_;
  nn::RowVector<double> row_;
  std::vector<int64_t> indices_;
};

}  // namespace rl::pg
