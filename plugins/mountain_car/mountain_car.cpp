#include "mountain_car.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rl::mountain_car {

State dynamics(const State& s, int action) {
  using C = Constants;
  auto [position, velocity] = s;
  velocity += (action - 1) * C::force + std::cos(3.0 * position) * (-C::gravity);
  velocity = std::clamp(velocity, -C::max_speed, C::max_speed);
  position += velocity;
  position = std::clamp(position, C::min_position, C::max_position);
  if (position == C::min_position && velocity < 0.0) velocity = 0.0;  // inelastic wall
  return {position, velocity};
}

MountainCar::MountainCar(const sdk::Params& params, const sdk::Host&)
    : MountainCar(Config::schema.read(params, "mountain_car")) {}

MountainCar::MountainCar(const Config& config)
    : max_episode_steps_(config.max_episode_steps), goal_velocity_(config.goal_velocity) {
  Config::schema.check(config, "mountain_car");
}

sdk::Space MountainCar::observation_space() const {
  using C = Constants;
  return sdk::Space::box({2}, {C::min_position, -C::max_speed}, {C::max_position, C::max_speed});
}

sdk::Space MountainCar::action_space() const { return sdk::Space::discrete(3); }

void MountainCar::reset(uint64_t seed, std::span<double> observation) {
  rng_.reseed(seed);
  state_ = {rng_.uniform(-0.6, -0.4), 0.0};
  steps_ = 0;
  reached_goal_ = false;
  max_position_ = state_[0];
  observation[0] = state_[0];
  observation[1] = state_[1];
}

sdk::StepResult MountainCar::step(std::span<const double> action, std::span<double> observation) {
  state_ = dynamics(state_, static_cast<int>(action[0]));
  ++steps_;
  max_position_ = std::max(max_position_, state_[0]);
  sdk::StepResult r;
  r.reward = -1.0;
  r.terminated = state_[0] >= Constants::goal_position && state_[1] >= goal_velocity_;
  r.truncated = !r.terminated && steps_ >= max_episode_steps_;
  reached_goal_ = reached_goal_ || r.terminated;
  observation[0] = state_[0];
  observation[1] = state_[1];
  return r;
}

void MountainCar::episode_metrics(std::vector<sdk::Metric>& out) const {
  out.push_back({"success", reached_goal_ ? 1.0 : 0.0});
  out.push_back({"max_position", max_position_});
}

void MountainCar::save(sdk::ByteWriter& out) const {
  out.rng(rng_);
  out.pod(state_);
  out.pod(steps_);
  out.pod<uint8_t>(reached_goal_ ? 1 : 0);
  out.pod(max_position_);
}

void MountainCar::load(sdk::ByteReader& in) {
  in.rng(rng_);
  in.pod(state_);
  in.pod(steps_);
  reached_goal_ = in.pod<uint8_t>() != 0;
  in.pod(max_position_);
}

std::string MountainCar::render_ansi() const {
  // A 60-column strip of the track from −1.2 to 0.6 with the car (C) and the flag (|).
  using C = Constants;
  constexpr int width = 60;
  const auto column = [](double x) {
    return std::clamp(
        static_cast<int>((x - C::min_position) / (C::max_position - C::min_position) * (width - 1)),
        0, width - 1);
  };
  std::string strip(width, '_');
  strip[column(C::goal_position)] = '|';
  strip[column(state_[0])] = 'C';
  std::ostringstream s;
  s << strip << "\nposition " << state_[0] << "  velocity " << state_[1] << "  step " << steps_
    << "\n";
  return s.str();
}

}  // namespace rl::mountain_car
