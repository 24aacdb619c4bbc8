#include "lqr_controller.hpp"

#include <algorithm>

#include "riccati.hpp"

namespace rl::lqr {

LqrController::LqrController(const vehicle::VehicleParams& vehicle, const LqrWeights& weights)
    : vehicle_(vehicle), ss_(vehicle::solve_steady_state(vehicle)) {
  vehicle::LinearModel lin = vehicle::linearise(vehicle_, ss_);
  // Inputs in action units: delta = max_steer w_0, a_x = max_accel w_1.
  lin.b.col(0) *= vehicle_.max_steer();
  lin.b.col(1) *= vehicle_.max_accel;
  discrete_ = vehicle::discretise(lin, vehicle_.dt);
  const RiccatiSolution s = solve_dare(discrete_.a, discrete_.b, weights.q, weights.r);
  k_ = s.k;
  p_ = s.p;
  z_ss_ = vehicle::observation_of(ss_.x, vehicle_);
  w_ss_ << ss_.input.delta / vehicle_.max_steer(), ss_.input.a_x / vehicle_.max_accel;
}

std::array<double, 2> LqrController::act(std::span<const double> observation) const {
  const Eigen::Map<const vehicle::Vector5> z(observation.data());
  const Eigen::Vector2d w = w_ss_ - k_ * (z - z_ss_);
  return {std::clamp(w(0), -1.0, 1.0), std::clamp(w(1), -1.0, 1.0)};
}

}  // namespace rl::lqr
