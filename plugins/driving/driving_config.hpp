// Everything the `driving` environment is configured with: the shared vehicle
// parameters, the integrator, the reward weights, the lane limits, the
// disturbances and an optional fixed initial state.
#pragma once

#include <optional>
#include <rl/sdk.hpp>
#include <vector>
#include <vehicle/vehicle_params.hpp>

namespace rl::driving {

// r = c0 - c_rho |rho - radius| - c_psi psi^2 - c_u |u - u_exp|
//       - c_delta (delta / max_steer)^2 - c_a (a_x / max_accel)^2 - I_fail
struct RewardWeights {
  double c0;
  double c_rho;
  double c_psi;
  double c_u;
  double c_delta;  // on the normalised steer, i.e. 1/max_steer^2 on delta^2
  double c_a;      // on the normalised acceleration, i.e. c_a/max_accel^2 on a_x^2
  double fail_penalty;
};

// The parameters of `driving`: the vehicle's (shared with `lqr`), the reward
// weights and its own, each declared once, in `schema`.
struct DrivingConfig : vehicle::VehicleParams, RewardWeights {
  int substeps;
  // Leaving the lane: any of these exceeded ends the episode.
  double max_lateral_error;  // m
  double max_heading_error;  // rad
  double max_speed_error;    // m/s
  // Disturbances, drawn each step: F_ramp ~ N(ramp_mean, ramp_std) N,
  // a_noise ~ N(accel_noise_mean, accel_noise_std) m/s^2.
  double ramp_mean, ramp_std;
  double accel_noise_mean, accel_noise_std;
  // [rho - radius, psi, u - u_exp, v, omega] (5 numbers); random when absent.
  std::optional<std::vector<double>> initial_state;

  static constexpr auto schema = sdk::schema<DrivingConfig>(
      vehicle::kVehicleRows,
      sdk::param("substeps", &DrivingConfig::substeps, 4)
          .range(1, 1000)
          .doc("RK4 steps inside each environment step."),
      sdk::param("c0", &DrivingConfig::c0, 10.0).doc("Reward for each step in the lane."),
      sdk::param("c_rho", &DrivingConfig::c_rho, 1.3333333333333333)
          .min(0)
          .doc("Weight of |rho - radius| in the reward (default 2/1.5)."),
      sdk::param("c_psi", &DrivingConfig::c_psi, 2.0408163265306123)
          .min(0)
          .doc("Weight of psi^2 in the reward (default 0.25/0.35^2)."),
      sdk::param("c_u", &DrivingConfig::c_u, 0.625)
          .min(0)
          .doc("Weight of |u - u_exp| in the reward (default 1.25/2)."),
      sdk::param("c_delta", &DrivingConfig::c_delta, 1.0)
          .min(0)
          .doc("Weight of (delta / max_steer)^2 in the reward, i.e. c_delta / max_steer^2 on "
               "delta^2."),
      sdk::param("c_a", &DrivingConfig::c_a, 0.5)
          .min(0)
          .doc("Weight of (a_x / max_accel)^2 in the reward, i.e. c_a / max_accel^2 on a_x^2."),
      sdk::param("fail_penalty", &DrivingConfig::fail_penalty, 100.0)
          .min(0)
          .doc("Subtracted from the reward of the step that leaves the lane (I_fail)."),
      sdk::param("max_lateral_error", &DrivingConfig::max_lateral_error, 5.0)
          .min(0.01)
          .doc("The lane's half-width in m: |rho - radius| beyond it ends the episode."),
      sdk::param("max_heading_error", &DrivingConfig::max_heading_error, 1.0471975511965976)
          .range(0.01, 1.5)
          .doc("|psi| beyond it (rad, default pi/3) ends the episode."),
      sdk::param("max_speed_error", &DrivingConfig::max_speed_error, 5.0)
          .min(0.01)
          .doc("|u - u_exp| beyond it (m/s) ends the episode."),
      sdk::param("ramp_mean", &DrivingConfig::ramp_mean, 0.0)
          .doc("Mean of the lateral road-ramp force F_ramp in N, drawn each step."),
      sdk::param("ramp_std", &DrivingConfig::ramp_std, 200.0)
          .min(0)
          .doc("Standard deviation of F_ramp in N; 0 for none (then F_ramp = ramp_mean)."),
      sdk::param("accel_noise_mean", &DrivingConfig::accel_noise_mean, 0.0)
          .doc("Mean of the longitudinal acceleration noise a_noise in m/s^2, drawn each step."),
      sdk::param("accel_noise_std", &DrivingConfig::accel_noise_std, 0.05)
          .min(0)
          .doc("Standard deviation of a_noise in m/s^2; 0 for none (then a_noise = "
               "accel_noise_mean)."),
      sdk::param("initial_state", &DrivingConfig::initial_state)
          .doc("Fixed start [rho - radius, psi, u - u_exp, v, omega] (the observation's order); "
               "drawn at random at each reset when absent."));

  const vehicle::VehicleParams& vehicle() const { return *this; }
  const RewardWeights& reward() const { return *this; }
};

// Checks each parameter against its row, then what the rows cannot express;
// throws rl::sdk::invalid_argument naming the parameter.
void validate(const DrivingConfig& c);

}  // namespace rl::driving
