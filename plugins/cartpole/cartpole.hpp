// `cartpole`: Gymnasium's CartPole-v1 (Barto, Sutton & Anderson 1983, with
// the equations of Florian 2005 as Gymnasium writes them), explicit Euler.
//
// Observation (x, ẋ, θ, θ̇); action 0 pushes the cart left with 10 N, 1 right.
// Reward 1 on every step, the terminating one included. The episode
// terminates when |x| > 2.4 m or |θ| > 12°, and is truncated after
// `max_episode_steps` (500) steps. Gymnasium keeps its state in float64 and
// casts observations to float32; here observations are the float64 state.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <rl/sdk.hpp>
#include <span>
#include <string>
#include <vector>

namespace rl::cartpole {

// Gymnasium's constants for CartPole-v1.
struct Constants {
  static constexpr double gravity = 9.8;
  static constexpr double masscart = 1.0;
  static constexpr double masspole = 0.1;
  static constexpr double total_mass = masspole + masscart;
  static constexpr double length = 0.5;  // half the pole's length
  static constexpr double polemass_length = masspole * length;
  static constexpr double force_mag = 10.0;
  static constexpr double tau = 0.02;  // seconds between state updates
  static constexpr double theta_threshold = 12.0 * 2.0 * std::numbers::pi / 360.0;
  static constexpr double x_threshold = 2.4;
};

// The parameters of `cartpole`: each declared once, in `schema`.
struct Config {
  int64_t max_episode_steps;  // truncation after this many steps

  static constexpr auto schema = sdk::schema<Config>(
      sdk::param("max_episode_steps", &Config::max_episode_steps, 500)
          .min(1)
          .doc("Steps after which the environment truncates the episode (CartPole-v1: 500)."));
};

// (x, x_dot, theta, theta_dot)
using State = std::array<double, 4>;

// One Euler step of the cart-pole equations of motion under `force`.
State euler_step(const State& s, double force);

// True when the state lies outside |x| <= 2.4, |theta| <= 12 degrees.
bool out_of_bounds(const State& s);

class CartPole : public sdk::Env, public sdk::Checkpointable, public sdk::AnsiRender {
 public:
  CartPole(const sdk::Params& params, const sdk::Host& host);
  // Throws sdk::invalid_argument for a parameter outside its schema row.
  explicit CartPole(const Config& config = Config::schema.defaults());

  sdk::Space observation_space() const override;
  sdk::Space action_space() const override;
  void reset(uint64_t seed, std::span<double> observation) override;
  sdk::StepResult step(std::span<const double> action, std::span<double> observation) override;
  void episode_metrics(std::vector<sdk::Metric>& out) const override;

  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;
  std::string render_ansi() const override;

  const State& state() const { return state_; }
  void set_state(const State& s) { state_ = s; }
  int64_t steps() const { return steps_; }

 private:
  int64_t max_episode_steps_;
  sdk::Rng rng_;
  State state_{};
  int64_t steps_ = 0;
  bool fell_ = false;
};

}  // namespace rl::cartpole
