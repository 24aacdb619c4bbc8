#include "pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace rl::pendulum {

using std::numbers::pi;

double angle_normalize(double theta) {
  const double two_pi = 2.0 * pi;
  const double x = theta + pi;
  return x - two_pi * std::floor(x / two_pi) - pi;
}

State dynamics(const State& s, double u, double g) {
  using C = Constants;
  double theta_dot =
      s.theta_dot +
      (3.0 * g / (2.0 * C::l) * std::sin(s.theta) + 3.0 / (C::m * C::l * C::l) * u) * C::dt;
  theta_dot = std::clamp(theta_dot, -C::max_speed, C::max_speed);
  return {s.theta + theta_dot * C::dt, theta_dot};
}

double reward(const State& s, double u) {
  const double th = angle_normalize(s.theta);
  return -(th * th + 0.1 * s.theta_dot * s.theta_dot + 0.001 * u * u);
}

void Config::validate() const {
  schema.check(*this, "pendulum");
  if (!std::isfinite(g)) sdk::bad_param("pendulum", "g", g, "must be finite");
}

Pendulum::Pendulum(const sdk::Params& params, const sdk::Host&)
    : Pendulum(Config::schema.read(params, "pendulum")) {}

Pendulum::Pendulum(const Config& config)
    : g_(config.g), max_episode_steps_(config.max_episode_steps) {
  config.validate();
}

sdk::Space Pendulum::observation_space() const {
  return sdk::Space::box({3}, {-1.0, -1.0, -Constants::max_speed},
                         {1.0, 1.0, Constants::max_speed});
}

sdk::Space Pendulum::action_space() const {
  return sdk::Space::box(1, -Constants::max_torque, Constants::max_torque);
}

void Pendulum::observe(std::span<double> observation) const {
  observation[0] = std::cos(state_.theta);
  observation[1] = std::sin(state_.theta);
  observation[2] = state_.theta_dot;
}

void Pendulum::reset(uint64_t seed, std::span<double> observation) {
  rng_.reseed(seed);
  state_.theta = rng_.uniform(-pi, pi);
  state_.theta_dot = rng_.uniform(-1.0, 1.0);
  steps_ = 0;
  upright_run_ = 0;
  observe(observation);
}

sdk::StepResult Pendulum::step(std::span<const double> action, std::span<double> observation) {
  const double u = std::clamp(action[0], -Constants::max_torque, Constants::max_torque);
  const double r = reward(state_, u);
  state_ = dynamics(state_, u, g_);
  ++steps_;
  upright_run_ = std::abs(angle_normalize(state_.theta)) < success_angle ? upright_run_ + 1 : 0;
  observe(observation);
  return {r, false, steps_ >= max_episode_steps_};
}

void Pendulum::episode_metrics(std::vector<sdk::Metric>& out) const {
  out.push_back({"success", upright_run_ >= success_window ? 1.0 : 0.0});
}

void Pendulum::save(sdk::ByteWriter& out) const {
  out.rng(rng_);
  out.pod(state_.theta);
  out.pod(state_.theta_dot);
  out.pod(steps_);
  out.pod(upright_run_);
}

void Pendulum::load(sdk::ByteReader& in) {
  in.rng(rng_);
  in.pod(state_.theta);
  in.pod(state_.theta_dot);
  in.pod(steps_);
  in.pod(upright_run_);
}

std::string Pendulum::render_ansi() const {
  std::ostringstream s;
  s << "pendulum: theta = " << angle_normalize(state_.theta)
    << " rad from upright, theta_dot = " << state_.theta_dot << " rad/s, step " << steps_ << "\n";
  return s.str();
}

}  // namespace rl::pendulum
