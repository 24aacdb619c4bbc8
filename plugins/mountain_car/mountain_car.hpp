// `mountain_car`: Gymnasium's MountainCar-v0 (Moore 1990; S&B example 10.1).
//
// Observation (position, velocity) in [−1.2, 0.6] × [−0.07, 0.07]; actions
// 0 = push left, 1 = no push, 2 = push right. Each step:
//   velocity ← clip(velocity + (a − 1)·force − cos(3·position)·gravity, ±0.07)
//   position ← clip(position + velocity, −1.2, 0.6)
//   at the left wall (position = −1.2) a negative velocity becomes 0
// (the inelastic collision). Reward −1 on every step. The episode terminates
// when position ≥ 0.5 and velocity ≥ goal_velocity (0), and is truncated after
// `max_episode_steps` (200, Gymnasium's TimeLimit). Reset: position ~
// U(−0.6, −0.4), velocity 0. Gymnasium keeps the state in float64 and casts
// observations to float32; here observations are the float64 state.
#pragma once

#include <array>
#include <cstdint>
#include <rl/sdk.hpp>
#include <span>
#include <string>
#include <vector>

namespace rl::mountain_car {

// Gymnasium's constants for MountainCar-v0.
struct Constants {
  static constexpr double min_position = -1.2;
  static constexpr double max_position = 0.6;
  static constexpr double max_speed = 0.07;
  static constexpr double goal_position = 0.5;
  static constexpr double force = 0.001;
  static constexpr double gravity = 0.0025;
};

// (position, velocity)
using State = std::array<double, 2>;

// One step of the dynamics under action 0, 1 or 2.
State dynamics(const State& s, int action);

// The parameters of `mountain_car`: each declared once, in `schema`.
struct Config {
  int64_t max_episode_steps;  // truncation after this many steps
  double goal_velocity;       // velocity needed at the goal position to terminate

  static constexpr auto schema = sdk::schema<Config>(
      sdk::param("max_episode_steps", &Config::max_episode_steps, 200)
          .min(1)
          .doc("Steps after which the environment truncates the episode (MountainCar-v0: 200)."),
      sdk::param("goal_velocity", &Config::goal_velocity, 0.0)
          .doc("Velocity the car needs at position 0.5 to terminate (MountainCar-v0: 0)."));
};

class MountainCar : public sdk::Env, public sdk::Checkpointable, public sdk::AnsiRender {
 public:
  MountainCar(const sdk::Params& params, const sdk::Host& host);
  // Throws sdk::invalid_argument for a parameter outside its schema row.
  explicit MountainCar(const Config& config = Config::schema.defaults());

  sdk::Space observation_space() const override;
  sdk::Space action_space() const override;
  void reset(uint64_t seed, std::span<double> observation) override;
  sdk::StepResult step(std::span<const double> action, std::span<double> observation) override;
  // `success` (reached the goal) and `max_position` (rightmost position).
  void episode_metrics(std::vector<sdk::Metric>& out) const override;

  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;
  std::string render_ansi() const override;

  const State& state() const { return state_; }
  void set_state(const State& s) { state_ = s; }
  int64_t steps() const { return steps_; }

 private:
  int64_t max_episode_steps_;
  double goal_velocity_;
  sdk::Rng rng_;
  State state_{};
  int64_t steps_ = 0;
  bool reached_goal_ = false;
  double max_position_ = Constants::min_position;
};

}  // namespace rl::mountain_car
