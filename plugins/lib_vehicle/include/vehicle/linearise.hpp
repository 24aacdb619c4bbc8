// The bicycle model linearised around steady-state cornering, and its
// zero-order-hold discretisation.
//
// State z = (rho - radius, psi, u - u_exp, v, omega), the environment's
// observation; input w = (delta, a_x) in rad and m/s^2.
//   z' ~= A (z - z_ss) + B (w - w_ss)                     (continuous)
//   z_{k+1} - z_ss ~= A_d (z_k - z_ss) + B_d (w_k - w_ss)  (sampled every dt)
#pragma once

#include <Eigen/Core>
#include <vehicle/steady_state.hpp>

namespace rl::vehicle {

using Matrix5 = Eigen::Matrix<double, 5, 5>;
using Matrix52 = Eigen::Matrix<double, 5, 2>;
using Vector5 = Eigen::Matrix<double, 5, 1>;

struct LinearModel {
  Matrix5 a;
  Matrix52 b;
};

// The observation-ordered vector of a state.
Vector5 observation_of(const State& x, const VehicleParams& p);

// Jacobians of the right-hand side at the steady state, by central differences.
LinearModel linearise(const VehicleParams& p, const SteadyState& ss);

// Exact discretisation under a zero-order hold over dt:
// exp([[A, B], [0, 0]] dt) = [[A_d, B_d], [0, I]].
LinearModel discretise(const LinearModel& continuous, double dt);

}  // namespace rl::vehicle
