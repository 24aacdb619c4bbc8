#include "driving_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace rl::driving {

DrivingEnv::DrivingEnv(const sdk::Params& params, const sdk::Host&)
    : DrivingEnv(DrivingConfig::schema.read(params, "driving")) {}

DrivingEnv::DrivingEnv(const DrivingConfig& config) : config_(config), model_(config.vehicle()) {
  validate(config_);
}

sdk::Space DrivingEnv::observation_space() const {
  const double inf = std::numeric_limits<double>::infinity();
  return sdk::Space::box({5}, {-inf}, {inf});
}

sdk::Space DrivingEnv::action_space() const { return sdk::Space::box(2, -1.0, 1.0); }

void DrivingEnv::reset(uint64_t seed, std::span<double> observation) {
  rng_.reseed(seed);
  const double u_exp = config_.u_exp;
  std::array<double, 5> s;
  if (config_.initial_state) {
    std::copy_n(config_.initial_state->begin(), 5, s.begin());
  } else {
    // Clipped normal draws, in the observation's order. A lane narrower than
    // the defaults also narrows the clip, to 90% of its limit, so that every
    // episode starts inside it.
    const auto draw = [&](double std, double clip) {
      return std::clamp(rng_.normal(0.0, std), -clip, clip);
    };
    const double pi = std::numbers::pi;
    s[0] = draw(0.7, std::min(2.1, 0.9 * config_.max_lateral_error));
    s[1] = draw(pi / 18.0, std::min(pi / 6.0, 0.9 * config_.max_heading_error));
    s[2] = draw(1.0, std::min(3.0, 0.9 * config_.max_speed_error));
    s[3] = draw(0.1, 0.3);
    s[4] = draw(0.1, 0.3);
  }
  x_ = {s[0], s[1], u_exp + s[2], s[3], s[4], 0.0};
  steps_ = 0;
  sum_abs_d_rho_ = max_abs_d_rho_ = sum_abs_psi_ = sum_abs_d_u_ = 0.0;
  failed_ = false;
  last_terms_ = {};
  trajectory_.clear();
  record(0.0, 0.0);
  write_observation(observation);
}

sdk::StepResult DrivingEnv::step(std::span<const double> action, std::span<double> observation) {
  const vehicle::VehicleParams& p = config_.vehicle();
  const double steer = action[0], accel = action[1];
  vehicle::Disturbance d;
  d.f_ramp = config_.ramp_mean + (config_.ramp_std > 0.0 ? config_.ramp_std * rng_.normal() : 0.0);
  d.a_noise = config_.accel_noise_mean +
              (config_.accel_noise_std > 0.0 ? config_.accel_noise_std * rng_.normal() : 0.0);
  x_ = model_.step(x_, {steer * p.max_steer(), accel * p.max_accel}, d, p.dt, config_.substeps);
  ++steps_;
  failed_ = left_lane();
  last_terms_ =
      reward_terms(config_.reward(), x_.d_rho, x_.psi, x_.u - p.u_exp, steer, accel, failed_);
  record(steer, accel);
  write_observation(observation);
  return {last_terms_.total(), failed_, false};
}

bool DrivingEnv::left_lane() const {
  // Written so that a NaN state counts as having left the lane.
  return !(std::abs(x_.d_rho) <= config_.max_lateral_error) ||
         !(std::abs(x_.psi) <= config_.max_heading_error) ||
         !(std::abs(x_.u - config_.u_exp) <= config_.max_speed_error);
}

void DrivingEnv::write_observation(std::span<double> o) const {
  o[0] = x_.d_rho;
  o[1] = x_.psi;
  o[2] = x_.u - config_.u_exp;
  o[3] = x_.v;
  o[4] = x_.omega;
}

void DrivingEnv::record(double steer, double accel) {
  const double d_u = x_.u - config_.u_exp;
  sum_abs_d_rho_ += std::abs(x_.d_rho);
  max_abs_d_rho_ = std::max(max_abs_d_rho_, std::abs(x_.d_rho));
  sum_abs_psi_ += std::abs(x_.psi);
  sum_abs_d_u_ += std::abs(d_u);
  if (trajectory_.size() < kMaxRecorded)
    trajectory_.push_back(
        {static_cast<double>(steps_) * config_.dt, x_.d_rho, x_.psi, d_u, x_.theta, steer, accel});
}

void DrivingEnv::episode_metrics(std::vector<sdk::Metric>& out) const {
  const double n = static_cast<double>(steps_ + 1);
  out.push_back({"mean_abs_lateral_error", sum_abs_d_rho_ / n});
  out.push_back({"max_abs_lateral_error", max_abs_d_rho_});
  out.push_back({"mean_abs_heading_error", sum_abs_psi_ / n});
  out.push_back({"mean_abs_speed_error", sum_abs_d_u_ / n});
  out.push_back({"failed", failed_ ? 1.0 : 0.0});
  out.push_back({"success", failed_ ? 0.0 : 1.0});
  // Arc length along the centre line: radius times the angle travelled.
  out.push_back({"distance", config_.radius * x_.theta});
}

void DrivingEnv::save(sdk::ByteWriter& out) const {
  out.rng(rng_);
  out.pod(x_);
  out.pod(last_terms_);
  out.pod<uint64_t>(steps_);
  out.pod(sum_abs_d_rho_);
  out.pod(max_abs_d_rho_);
  out.pod(sum_abs_psi_);
  out.pod(sum_abs_d_u_);
  out.pod<uint8_t>(failed_ ? 1 : 0);
  out.vector(trajectory_);
}

void DrivingEnv::load(sdk::ByteReader& in) {
  in.rng(rng_);
  in.pod(x_);
  in.pod(last_terms_);
  steps_ = static_cast<size_t>(in.pod<uint64_t>());
  in.pod(sum_abs_d_rho_);
  in.pod(max_abs_d_rho_);
  in.pod(sum_abs_psi_);
  in.pod(sum_abs_d_u_);
  failed_ = in.pod<uint8_t>() != 0;
  in.vector(trajectory_);
  if (trajectory_.size() != std::min(steps_ + 1, kMaxRecorded))
    throw sdk::Error(RL_STATUS_IO,
                     "driving checkpoint: corrupt (the path does not match the step count)");
}

}  // namespace rl::driving
