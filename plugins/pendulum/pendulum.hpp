// `pendulum`: Gymnasium's Pendulum-v1, the torque-limited swing-up.
//
// State (θ, θ̇) with θ = 0 upright; action u ∈ [−2, 2] N m. One step, in
// Gymnasium's order (semi-implicit Euler, dt = 0.05):
//   cost = norm(θ)² + 0.1 θ̇² + 0.001 u²                 (reward = −cost)
//   θ̇' = clip(θ̇ + (3g/(2l) sin θ + 3/(m l²) u) dt, −8, 8)
//   θ'  = θ + θ̇' dt
// with norm(θ) the angle wrapped into [−π, π). Observation (cos θ, sin θ, θ̇).
// Reset draws θ ~ U(−π, π), θ̇ ~ U(−1, 1). Never terminates; truncated after
// `max_episode_steps` (200, Gymnasium's TimeLimit). Gymnasium clips u to ±2;
// here the action space is that box, so out-of-box actions are refused before
// step. Observations are the float64 state (Gymnasium casts to float32).
//
// Episode metric `success`: 1 when |norm(θ)| < 0.5 rad at each of the last 50
// steps of the episode (the pendulum swung up and stayed up), else 0.
#pragma once

#include <cstdint>
#include <rl/sdk.hpp>
#include <span>
#include <string>
#include <vector>

namespace rl::pendulum {

struct Constants {
  static constexpr double max_speed = 8.0;
  static constexpr double max_torque = 2.0;
  static constexpr double dt = 0.05;
  static constexpr double m = 1.0;
  static constexpr double l = 1.0;
};

struct State {
  double theta = 0.0;
  double theta_dot = 0.0;
};

// θ wrapped into [−π, π): ((θ + π) mod 2π) − π with a floored modulo, as numpy's %.
double angle_normalize(double theta);

// One step of the dynamics above under torque u (already in [−2, 2]).
State dynamics(const State& s, double u, double g);

// −(norm(θ)² + 0.1 θ̇² + 0.001 u²), evaluated at the state before the step.
double reward(const State& s, double u);

// The parameters of `pendulum`: each declared once, in `schema`.
struct Config {
  double g;                   // acceleration of gravity, m/s²
  int64_t max_episode_steps;  // truncation after this many steps

  static constexpr auto schema = sdk::schema<Config>(
      sdk::param("g", &Config::g, 10.0).doc("Acceleration of gravity in m/s^2 (Pendulum-v1: 10)."),
      sdk::param("max_episode_steps", &Config::max_episode_steps, 200)
          .min(1)
          .doc("Steps after which the environment truncates the episode (Pendulum-v1: 200)."));

  // Checks each parameter against its row, and that g is finite; throws
  // sdk::invalid_argument naming the parameter.
  void validate() const;
};

class Pendulum : public sdk::Env, public sdk::Checkpointable, public sdk::AnsiRender {
 public:
  static constexpr int64_t success_window = 50;
  static constexpr double success_angle = 0.5;

  Pendulum(const sdk::Params& params, const sdk::Host& host);
  explicit Pendulum(const Config& config = Config::schema.defaults());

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
  void observe(std::span<double> observation) const;

  double g_;
  int64_t max_episode_steps_;
  sdk::Rng rng_;
  State state_{};
  int64_t steps_ = 0;
  int64_t upright_run_ = 0;  // consecutive most recent steps with |norm(θ)| < 0.5
};

}  // namespace rl::pendulum
