#include "cartpole.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace rl::cartpole {

using C = Constants;

State euler_step(const State& s, double force) {
  const auto [x, x_dot, theta, theta_dot] = s;
  const double costheta = std::cos(theta);
  const double sintheta = std::sin(theta);
  // Florian (2005), eqs. 21–22 without friction, in Gymnasium's order:
  // temp = (F + m_p l θ̇² sin θ) / (m_c + m_p)
  const double temp =
      (force + C::polemass_length * theta_dot * theta_dot * sintheta) / C::total_mass;
  // θ̈ = (g sin θ − cos θ · temp) / (l (4/3 − m_p cos² θ / (m_c + m_p)))
  const double thetaacc =
      (C::gravity * sintheta - costheta * temp) /
      (C::length * (4.0 / 3.0 - C::masspole * costheta * costheta / C::total_mass));
  // ẍ = temp − m_p l θ̈ cos θ / (m_c + m_p)
  const double xacc = temp - C::polemass_length * thetaacc * costheta / C::total_mass;
  // Explicit Euler: positions advance with the old velocities.
  return {x + C::tau * x_dot, x_dot + C::tau * xacc, theta + C::tau * theta_dot,
          theta_dot + C::tau * thetaacc};
}

bool out_of_bounds(const State& s) {
  return s[0] < -C::x_threshold || s[0] > C::x_threshold || s[2] < -C::theta_threshold ||
         s[2] > C::theta_threshold;
}

CartPole::CartPole(const sdk::Params& params, const sdk::Host&)
    : CartPole(Config::schema.read(params, "cartpole")) {}

CartPole::CartPole(const Config& config) : max_episode_steps_(config.max_episode_steps) {
  Config::schema.check(config, "cartpole");
}

sdk::Space CartPole::observation_space() const {
  // Gymnasium's bounds: twice the termination limits, float32's largest
  // value for the velocities.
  const double big = static_cast<double>(std::numeric_limits<float>::max());
  const std::vector<double> high = {2.0 * C::x_threshold, big, 2.0 * C::theta_threshold, big};
  return sdk::Space::box({4}, {-high[0], -high[1], -high[2], -high[3]}, high);
}

sdk::Space CartPole::action_space() const { return sdk::Space::discrete(2); }

void CartPole::reset(uint64_t seed, std::span<double> observation) {
  rng_.reseed(seed);
  for (double& v : state_) v = rng_.uniform(-0.05, 0.05);  // U(−0.05, 0.05)⁴
  steps_ = 0;
  fell_ = false;
  for (size_t i = 0; i < 4; ++i) observation[i] = state_[i];
}

sdk::StepResult CartPole::step(std::span<const double> action, std::span<double> observation) {
  const double force = action[0] == 1.0 ? C::force_mag : -C::force_mag;
  state_ = euler_step(state_, force);
  ++steps_;
  for (size_t i = 0; i < 4; ++i) observation[i] = state_[i];
  sdk::StepResult r;
  r.reward = 1.0;  // every step, the terminating one included
  r.terminated = out_of_bounds(state_);
  // A terminal state is not truncated, even on the last allowed step.
  r.truncated = !r.terminated && steps_ >= max_episode_steps_;
  fell_ = r.terminated;
  return r;
}

void CartPole::episode_metrics(std::vector<sdk::Metric>& out) const {
  out.push_back({"success", (!fell_ && steps_ >= max_episode_steps_) ? 1.0 : 0.0});
}

void CartPole::save(sdk::ByteWriter& out) const {
  out.rng(rng_);
  out.pod(state_);
  out.pod(steps_);
  out.pod(static_cast<uint8_t>(fell_));
}

void CartPole::load(sdk::ByteReader& in) {
  in.rng(rng_);
  in.pod(state_);
  in.pod(steps_);
  fell_ = in.pod<uint8_t>() != 0;
}

std::string CartPole::render_ansi() const {
  // A 49-column track for x in [−2.4, 2.4]; the pole's lean as a character.
  constexpr int width = 49;
  const double u = (state_[0] + C::x_threshold) / (2.0 * C::x_threshold);
  int col = static_cast<int>(std::lround(u * (width - 1)));
  col = col < 0 ? 0 : (col >= width ? width - 1 : col);
  const char pole = state_[2] > 0.05 ? '/' : (state_[2] < -0.05 ? '\\' : '|');
  std::string top(width, ' '), cart(width, ' ');
  top[col] = pole;
  cart[col] = '#';
  std::ostringstream s;
  s << top << "\n"
    << cart << "\n"
    << std::string(width, '=') << "\n"
    << "step " << steps_ << "  x " << state_[0] << "  x_dot " << state_[1] << "  theta "
    << state_[2] << "  theta_dot " << state_[3] << "\n";
  return s.str();
}

}  // namespace rl::cartpole
