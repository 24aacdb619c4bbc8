#include "linear_td_agent.hpp"

#include <cmath>
#include <rl/features/fourier_basis.hpp>

#include "make_features.hpp"
#include "semi_gradient_q_learning.hpp"
#include "semi_gradient_sarsa.hpp"

namespace rl::linear_td {

namespace {

// The Config from the parameters, checked; the values it leaves unused are
// logged through `host`.
Config read_config(const sdk::Params& params, const sdk::Host& host) {
  Config c = Config::schema.read(params, "linear_td");
  c.validate();
  c.log_unused(host);
  return c;
}

const Config& validated(const Config& c) {
  c.validate();
  return c;
}

size_t check_action_space(const sdk::Space& action) {
  if (!action.is_discrete())
    throw sdk::invalid_argument("linear_td: needs a discrete action space; this one is a box");
  return action.n();
}

}  // namespace

LinearTdAgent::LinearTdAgent(const sdk::Params& params, const sdk::Space& observation,
                             const sdk::Space& action, const sdk::Host& host, uint64_t seed)
    : LinearTdAgent(read_config(params, host), observation, action, seed) {}

LinearTdAgent::LinearTdAgent(const Config& config, const sdk::Space& observation,
                             const sdk::Space& action, uint64_t seed)
    : config_(validated(config)),
      actions_(check_action_space(action)),
      features_(make_features(config_, observation)),
      q_(features_->dimension(), actions_, config_.initial_weight),
      rng_(seed) {
  if (config_.fourier_scaled_alpha && config_.features == FeatureKind::Fourier)
    q_.set_feature_rates(static_cast<const features::FourierBasis&>(*features_).step_rates());
  if (config_.method == Method::Lstd) {
    if (features_->dimension() > 4096)
      throw sdk::invalid_argument(
          "linear_td: method = 'lstd' keeps a d×d matrix, and these "
          "features have d = " +
          std::to_string(features_->dimension()) +
          "; use at most 4096 features (fewer tiles, or hash_size)");
    lstd_.emplace(features_->dimension(), config_.lstd_regularizer);
  }
}

void LinearTdAgent::begin_episode(bool training) {
  training_ = training;
  first_step_ = true;
  a_next_.reset();
  episode_abs_td_error_ = 0.0;
  episode_updates_ = 0;
}

size_t LinearTdAgent::epsilon_greedy(const features::FeatureVector& x) {
  // With probability ε a uniformly random action, else argmax_a q̂(s, a, w).
  if (rng_.uniform() < epsilon()) return rng_.below(actions_);
  return q_.greedy(x, rng_);
}

void LinearTdAgent::act(std::span<const double> observation, bool explore,
                        std::span<double> action) {
  features_->compute(observation, x_);
  if (config_.method == Method::Lstd) {
    a_ = rng_.below(actions_);  // the evaluated policy: uniformly random
  } else if (training_ && a_next_) {
    a_ = *a_next_;  // SARSA: A' was chosen in observe()
  } else if (explore) {
    a_ = epsilon_greedy(x_);
  } else {
    a_ = q_.greedy(x_, rng_);
  }
  a_next_.reset();
  if (first_step_) {
    v_start_ = config_.method == Method::Lstd ? x_.dense(features_->dimension()).dot(lstd_->w())
                                              : q_.max_q(x_);
    first_step_ = false;
  }
  action[0] = static_cast<double>(a_);
}

void LinearTdAgent::observe(const sdk::Transition& t) {
  const bool terminal = t.terminated;
  features_->compute(t.next_observation, x_next_);
  double td_error = 0.0;
  switch (config_.method) {
    case Method::Sarsa: {
      size_t a_next = 0;
      if (!terminal) {
        a_next = epsilon_greedy(x_next_);
        a_next_ = a_next;
      }
      td_error = semi_gradient_sarsa(q_, config_.step_size(), config_.gamma, x_, a_, t.reward,
                                     x_next_, a_next, terminal);
      break;
    }
    case Method::QLearning:
      td_error = semi_gradient_q_learning(q_, config_.step_size(), config_.gamma, x_, a_, t.reward,
                                          x_next_, terminal);
      break;
    case Method::Lstd: {
      const auto d = features_->dimension();
      const Eigen::VectorXd x = x_.dense(d), x_next = x_next_.dense(d);
      td_error =
          t.reward + (terminal ? 0.0 : config_.gamma * x_next.dot(lstd_->w())) - x.dot(lstd_->w());
      lstd_->update(x, t.reward, x_next, terminal, config_.gamma);
      break;
    }
  }
  episode_abs_td_error_ += std::abs(td_error);
  ++episode_updates_;
  ++steps_;
}

void LinearTdAgent::end_episode(rl_episode_end_t) {
  if (training_) {
    ++episodes_;
    last_mean_abs_td_error_ =
        episode_updates_ > 0 ? episode_abs_td_error_ / static_cast<double>(episode_updates_) : 0.0;
  }
  a_next_.reset();
}

double LinearTdAgent::value(std::span<const double> observation) const {
  features_->compute(observation, scratch_);
  if (config_.method == Method::Lstd) return scratch_.dense(features_->dimension()).dot(lstd_->w());
  return q_.max_q(scratch_);
}

void LinearTdAgent::save(sdk::ByteWriter& out) const {
  out.vector(q_.weights());
  out.rng(rng_);
  out.pod(episodes_);
  out.pod(steps_);
  out.pod(last_mean_abs_td_error_);
  out.pod(v_start_);
  if (lstd_) {
    const auto& A_inv = lstd_->A_inverse();
    const auto& b = lstd_->b();
    out.vector(std::vector<double>(A_inv.data(), A_inv.data() + A_inv.size()));
    out.vector(std::vector<double>(b.data(), b.data() + b.size()));
  }
}

void LinearTdAgent::load(sdk::ByteReader& in) {
  std::vector<double> w;
  in.vector(w, static_cast<int64_t>(q_.weights().size()));
  q_.weights() = std::move(w);
  in.rng(rng_);
  in.pod(episodes_);
  in.pod(steps_);
  in.pod(last_mean_abs_td_error_);
  in.pod(v_start_);
  if (lstd_) {
    const auto d = static_cast<Eigen::Index>(features_->dimension());
    std::vector<double> A_inv, b;
    in.vector(A_inv, d * d);
    in.vector(b, d);
    lstd_->set_state(Eigen::Map<Eigen::MatrixXd>(A_inv.data(), d, d),
                     Eigen::Map<Eigen::VectorXd>(b.data(), d));
  }
}

void LinearTdAgent::training_metrics(std::vector<sdk::Metric>& out) const {
  double norm2 = 0.0;
  if (lstd_) {
    norm2 = lstd_->w().squaredNorm();
  } else {
    for (double w : q_.weights()) norm2 += w * w;
  }
  out.push_back({"epsilon", config_.method == Method::Lstd ? 1.0 : epsilon()});
  out.push_back({"episodes", static_cast<double>(episodes_)});
  out.push_back({"steps", static_cast<double>(steps_)});
  out.push_back({"mean_abs_td_error", last_mean_abs_td_error_});
  out.push_back({"v_start", v_start_});
  out.push_back({"weight_norm", std::sqrt(norm2)});
}

}  // namespace rl::linear_td
