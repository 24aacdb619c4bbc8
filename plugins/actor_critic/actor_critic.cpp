#include "actor_critic.hpp"

#include <algorithm>
#include <cmath>
#include <rl/nn/gaussian.hpp>
#include <string>
#include <utility>

namespace rl::pg {

void ActorCriticConfig::validate() const {
  schema.check(*this, "actor_critic");
  PolicyGradientParams::validate("actor_critic");
  for (const auto& [name, x] :
       {std::pair{"actor_lr", actor_lr}, std::pair{"critic_lr", critic_lr},
        std::pair{"reward_scale", reward_scale}, std::pair{"policy_init_scale", policy_init_scale}})
    if (!(x > 0.0) || !std::isfinite(x))
      sdk::bad_param("actor_critic", name, x, "must be a finite number > 0");
  if (!std::isfinite(td_clip))
    sdk::bad_param("actor_critic", "td_clip", td_clip,
                   "must be a finite number >= 0 (0: no clipping)");
  if (update_every > 1 && policy != Policy::stochastic)
    sdk::bad_param("actor_critic", "update_every", std::to_string(update_every),
                   "batched steps are offered for policy = \"stochastic\" only, so it must be 1 "
                   "here");
  if (policy == Policy::deterministic && critic == Critic::V)
    throw sdk::invalid_argument(
        "actor_critic: policy = \"deterministic\" with critic = \"V\" is refused: a deterministic "
        "policy is improved along grad_a of the critic, and a state-value critic gives that only "
        "through the environment, grad_a [r + gamma V(s')] = dr/da + gamma dV/ds' ds'/da, which "
        "needs the model's derivative ds'/da that a model-free agent does not have. Use critic = "
        "\"Q\" (the deterministic policy gradient) or policy = \"stochastic\".");
}

namespace {

const ActorCriticConfig& checked(const ActorCriticConfig& c, const sdk::Space& observation,
                                 const sdk::Space& action) {
  c.validate();
  if (c.policy == Policy::deterministic && action.is_discrete())
    throw sdk::invalid_argument(
        "actor_critic: policy = \"deterministic\" needs a box action space (it follows "
        "grad_a Q(s, a), which does not exist for discrete actions), and this environment's "
        "actions are discrete with n = " +
        std::to_string(action.n()) + ". Use policy = \"stochastic\".");
  if (!observation.is_box())
    throw sdk::invalid_argument(
        "actor_critic: the observation space is discrete; this agent needs a box of real features");
  return c;
}

}  // namespace

ActorCritic::ActorCritic(const sdk::Params& params, const sdk::Space& observation,
                         const sdk::Space& action, const sdk::Host&, uint64_t seed)
    : ActorCritic(ActorCriticConfig::schema.read(params, "actor_critic"), observation, action,
                  seed) {}

ActorCritic::ActorCritic(const ActorCriticConfig& config, const sdk::Space& observation,
                         const sdk::Space& action, uint64_t seed)
    : config_(checked(config, observation, action)),
      action_space_(action),
      deterministic_(config_.policy == Policy::deterministic),
      q_critic_(config_.critic == Critic::Q),
      squash_(config_.policy == Policy::stochastic && config_.squash == Squash::tanh &&
              action.is_box()),
      rng_(seed) {
  const auto f = nn_activation(config_.activation);
  const StepRule rule = config_.optimizer;
  if (deterministic_) {
    mu_.emplace(observation, action, config_.hidden, f, config_.actor_lr, rule, rng_);
    mu_->network().weight(mu_->network().layers() - 1) *= config_.policy_init_scale;
  } else {
    pi_.emplace(observation, action, config_.hidden, f, config_.actor_lr, rule,
                config_.log_std_init, rng_);
    pi_->network().weight(pi_->network().layers() - 1) *= config_.policy_init_scale;
  }
  if (q_critic_)
    q_.emplace(observation, action, config_.hidden, f, config_.critic_lr, rule, rng_);
  else
    v_.emplace(static_cast<int>(observation.size()), config_.hidden, f, config_.critic_lr, rule,
               rng_);
  s_.resize(observation.size());
  const size_t raw = pi_ ? static_cast<size_t>(pi_->raw_size()) : action.size();
  raw_.resize(raw);
  raw_next_.resize(raw);
  a_next_.resize(action.size());
  grad_a_.resize(action.size());
  if (action.is_box()) {
    const auto d = static_cast<nn::Index>(action.size());
    low_ = Eigen::Map<const Vec>(action.low().data(), d);
    high_ = Eigen::Map<const Vec>(action.high().data(), d);
    if (squash_ && !(low_.allFinite() && high_.allFinite()))
      throw sdk::invalid_argument(
          "actor_critic: squash = \"tanh\" maps into a bounded box, and the action box is "
          "unbounded");
  }
}

void ActorCritic::begin_episode(bool training) {
  training_ = training;
  I_ = 1.0;
  episode_steps_ = 0;
  sum_policy_loss_ = sum_value_loss_ = sum_entropy_ = 0.0;
}

void ActorCritic::act(std::span<const double> observation, bool explore, std::span<double> action) {
  if (pi_) {
    stochastic_action(observation, explore, raw_, action);
  } else {
    mu_->act(observation, action);
    if (explore) {
      // Behaviour policy: A = clip(μ(S) + N(0, (σ · half-width)²), low, high).
      for (size_t i = 0; i < action.size(); ++i) {
        const double a =
            action[i] + config_.exploration_noise * mu_->half_range()[i] * rng_.normal();
        action[i] = std::min(std::max(a, action_space_.low()[i]), action_space_.high()[i]);
      }
    }
  }
  std::copy(observation.begin(), observation.end(), s_.begin());
}

void ActorCritic::stochastic_action(std::span<const double> s, bool explore, std::span<double> raw,
                                    std::span<double> a) {
  pi_->act(s, explore, rng_, raw, a);
  if (squash_) {
    // A = low + (tanh u + 1)(high − low)/2 instead of clip(u).
    const auto d = static_cast<nn::Index>(a.size());
    const Eigen::Map<const Mat> u(raw.data(), d, 1);
    Eigen::Map<Mat> out(a.data(), d, 1);
    nn::gaussian::squash<double>(u, low_, high_, out);
  }
}

double ActorCritic::clipped_target(double target, double v) const {
  if (config_.td_clip == 0.0) return target;
  return v + std::clamp(target - v, -config_.td_clip, config_.td_clip);
}

void ActorCritic::observe(const sdk::Transition& t) {
  if (deterministic_)
    step_deterministic_q(t);
  else if (q_critic_)
    step_stochastic_q(t);
  else
    step_stochastic_v(t);
  if (config_.discount_gradient) I_ *= config_.gamma;
  ++steps_;
  ++episode_steps_;
}

void ActorCritic::end_episode(rl_episode_end_t) {
  if (!training_) return;
  if (!batch_r_.empty()) flush_stochastic_v();
  if (pi_ && q_critic_ && !batch_target_.empty()) flush_stochastic_q();
  ++episodes_;
  if (episode_steps_ > 0) {
    const double n = static_cast<double>(episode_steps_);
    policy_loss_ = sum_policy_loss_ / n;
    value_loss_ = sum_value_loss_ / n;
    entropy_ = sum_entropy_ / n;
  }
  training_ = false;
}

double ActorCritic::critic_value(std::span<const double> s, std::span<const double> a) {
  return v_ ? v_->value(s) : q_->value(s, a);
}

void ActorCritic::save(sdk::ByteWriter& out) const {
  out.string("actor_critic/1");
  out.rng(rng_);
  if (pi_) pi_->save(out);
  if (mu_) mu_->save(out);
  if (v_) v_->save(out);
  if (q_) q_->save(out);
  out.pod(episodes_);
  out.pod(steps_);
  out.pod(policy_loss_);
  out.pod(value_loss_);
  out.pod(entropy_);
}

void ActorCritic::load(sdk::ByteReader& in) {
  if (in.string() != "actor_critic/1")
    throw sdk::invalid_argument("checkpoint: not an actor_critic/1 agent state");
  in.rng(rng_);
  if (pi_) pi_->load(in);
  if (mu_) mu_->load(in);
  if (v_) v_->load(in);
  if (q_) q_->load(in);
  in.pod(episodes_);
  in.pod(steps_);
  in.pod(policy_loss_);
  in.pod(value_loss_);
  in.pod(entropy_);
}

void ActorCritic::training_metrics(std::vector<sdk::Metric>& out) const {
  out.push_back({"policy_loss", policy_loss_});
  out.push_back({"value_loss", value_loss_});
  out.push_back({"entropy", entropy_});
  out.push_back({"episodes", static_cast<double>(episodes_)});
  out.push_back({"steps", static_cast<double>(steps_)});
}

}  // namespace rl::pg
