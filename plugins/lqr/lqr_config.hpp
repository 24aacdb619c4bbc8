// The parameters of the `lqr` agent: the vehicle's (shared with the `driving`
// environment), then its weights, each declared once, in `schema`.
#pragma once

#include <rl/sdk.hpp>
#include <vehicle/vehicle_params.hpp>

namespace rl::lqr {

struct Config : vehicle::VehicleParams {
  sdk::RealMatrix q;  // 5 numbers (the diagonal) or a 5x5 matrix
  sdk::RealMatrix r;  // 2 numbers (the diagonal) or a 2x2 matrix

  static constexpr auto schema = sdk::schema<Config>(
      vehicle::kVehicleRows,
      sdk::param("q", &Config::q, {1.3333333333333333, 2.0408163265306123, 0.625, 0.0, 1.0})
          .doc("State weight Q on [rho - radius, psi, u - u_exp, v, omega] minus the steady "
               "state: the diagonal (5 numbers; default the reward's c_rho, c_psi, c_u, and 1 on "
               "the yaw rate to damp yaw from large heading errors) or a 5x5 matrix."),
      sdk::param("r", &Config::r, {1.0, 0.5})
          .doc("Input weight R on the normalised (steer, accel) minus the steady state: the "
               "diagonal (2 numbers, default the reward's c_delta, c_a) or a 2x2 matrix; "
               "positive definite."));

  const vehicle::VehicleParams& vehicle() const { return *this; }
};

}  // namespace rl::lqr
