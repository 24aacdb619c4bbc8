// LQR lane keeping: linearise the vehicle around steady-state cornering at
// u_exp on the circle, discretise over dt (zero-order hold), solve the
// discrete Riccati equation, and act by state feedback around the
// steady-state input,
//   w = w_ss - K (z - z_ss),  clipped to the action box [-1, 1]^2,
// with z the observation [rho - radius, psi, u - u_exp, v, omega] and w the
// normalised action (delta / max_steer, a_x / max_accel).
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <vehicle/linearise.hpp>
#include <vehicle/vehicle_params.hpp>

namespace rl::lqr {

struct LqrWeights {
  Eigen::Matrix<double, 5, 5> q;  // on z - z_ss
  Eigen::Matrix2d r;              // on the normalised w - w_ss
};

class LqrController {
 public:
  LqrController(const vehicle::VehicleParams& vehicle, const LqrWeights& weights);

  // The action for an observation, in [-1, 1]^2.
  std::array<double, 2> act(std::span<const double> observation) const;

  const vehicle::SteadyState& steady_state() const { return ss_; }
  const vehicle::LinearModel& discrete_model() const { return discrete_; }  // normalised input
  const Eigen::Matrix<double, 2, 5>& gain() const { return k_; }
  const Eigen::Matrix<double, 5, 5>& riccati_p() const { return p_; }
  const vehicle::Vector5& z_ss() const { return z_ss_; }
  const Eigen::Vector2d& w_ss() const { return w_ss_; }

 private:
  vehicle::VehicleParams vehicle_;
  vehicle::SteadyState ss_;
  vehicle::LinearModel discrete_;
  Eigen::Matrix<double, 2, 5> k_;
  Eigen::Matrix<double, 5, 5> p_;
  vehicle::Vector5 z_ss_;
  Eigen::Vector2d w_ss_;
};

}  // namespace rl::lqr
