// The hyper-parameters of `td3`: each declared once, in `schema`.
#pragma once

#include <cstdint>
#include <rl/sdk.hpp>
#include <vector>

namespace rl::td3 {

struct Config {
  std::vector<int> hidden;   // hidden layer sizes of actor and critics (ReLU)
  int64_t batch_size;        // N, transitions per update
  double actor_lr;           // Adam step size for φ
  double critic_lr;          // Adam step size for θ1, θ2
  double gamma;              // discount γ
  double tau;                // Polyak rate τ of the target networks
  double policy_noise;       // σ̃ of target policy smoothing, × half the action range
  double noise_clip;         // c, the clip of the smoothing noise, × half the range
  int64_t policy_delay;      // d, critic updates per actor and target update
  double exploration_noise;  // σ of the Gaussian exploration noise, × half the range
  int64_t warmup_steps;      // uniformly random actions before the actor acts
  int64_t buffer_size;       // replay capacity
  bool ddpg;                 // true: one critic, no smoothing, no delay (DDPG)

  static constexpr auto schema = sdk::schema<Config>(
      sdk::param("hidden", &Config::hidden, {64, 64})
          .range(1, 1 << 20)
          .doc("Hidden layer sizes of the actor and of each critic (ReLU)."),
      sdk::param("batch_size", &Config::batch_size, 100)
          .min(1)
          .doc("Transitions per minibatch update (the paper: 100)."),
      sdk::param("actor_lr", &Config::actor_lr, 0.001)
          .min(1e-12)
          .doc("Adam step size of the actor."),
      sdk::param("critic_lr", &Config::critic_lr, 0.001)
          .min(1e-12)
          .doc("Adam step size of the critics."),
      sdk::param("gamma", &Config::gamma, 0.99).range(0, 1).doc("Discount factor."),
      sdk::param("tau", &Config::tau, 0.005)
          .range(1e-12, 1)
          .doc("Polyak rate of the target networks: theta' <- tau theta + (1 - tau) theta'."),
      sdk::param("policy_noise", &Config::policy_noise, 0.2)
          .min(0)
          .doc("Std of the target policy smoothing noise, as a fraction of half the action "
               "range."),
      sdk::param("noise_clip", &Config::noise_clip, 0.5)
          .min(0)
          .doc("Clip of the target policy smoothing noise, as a fraction of half the action "
               "range."),
      sdk::param("policy_delay", &Config::policy_delay, 2)
          .min(1)
          .doc("Critic updates per actor and target update."),
      sdk::param("exploration_noise", &Config::exploration_noise, 0.1)
          .min(0)
          .doc("Std of the Gaussian exploration noise, as a fraction of half the action range."),
      sdk::param("warmup_steps", &Config::warmup_steps, 1000)
          .min(0)
          .doc("Training steps with uniformly random actions before the actor acts and "
               "learning starts."),
      sdk::param("buffer_size", &Config::buffer_size, 1000000)
          .range(1, 1e12)
          .doc("Replay buffer capacity in transitions."),
      sdk::param("ddpg", &Config::ddpg, false)
          .doc("Turn off TD3's three changes (twin critics, target smoothing, delay): DDPG."));

  // Checks each parameter against its row, then the rules between them;
  // throws sdk::invalid_argument naming the parameter.
  void validate() const;
};

}  // namespace rl::td3
