// The single-track ("bicycle") vehicle with Fiala tyres, in curvilinear
// coordinates relative to a circular road driven counter-clockwise.
//
//   rho'   = -u sin(psi) - v cos(psi)
//   psi'   = omega - (u cos(psi) - v sin(psi)) / rho
//   u'     = a_x + a_noise + v omega
//   m (v' + u omega) = F_Y1 cos(delta) + F_Y2 + F_ramp
//   I_zz omega'      = a F_Y1 cos(delta) - b F_Y2
//   alpha_1 = atan((v + a omega)/u) - delta,  alpha_2 = atan((v - b omega)/u)
//
// plus theta' = (u cos(psi) - v sin(psi)) / rho, the angle travelled around
// the circle (for the distance and the picture; it feeds nothing back).
#pragma once

#include <vehicle/vehicle_params.hpp>

namespace rl::vehicle {

struct State {
  double d_rho = 0.0;  // rho - radius, m (positive: outside the centre line)
  double psi = 0.0;    // heading error, rad (positive: toward the centre)
  double u = 0.0;      // longitudinal speed, m/s
  double v = 0.0;      // lateral speed, m/s (positive toward the centre)
  double omega = 0.0;  // yaw rate, rad/s
  double theta = 0.0;  // angle travelled around the circle, rad
};

struct Input {
  double delta = 0.0;  // front steering angle, rad
  double a_x = 0.0;    // commanded longitudinal acceleration, m/s^2
};

struct Disturbance {
  double f_ramp = 0.0;   // lateral road-ramp force, N
  double a_noise = 0.0;  // longitudinal acceleration noise, m/s^2
};

// Axle forces and slip angles at one state (for tests and plots).
struct TyreForces {
  double alpha_1, alpha_2;        // rad
  double f_y1, f_y2;              // N
  double friction_1, friction_2;  // mu' F_Z, N
};

class BicycleModel {
 public:
  explicit BicycleModel(const VehicleParams& p);

  const VehicleParams& params() const { return p_; }

  // What stays constant during one step: the input's trigonometry, each
  // axle's available friction and the disturbances.
  struct Held {
    double cos_delta, tan_delta;
    double friction_1, friction_2;
    double a_x, a_noise, f_ramp;
  };
  Held hold(const Input& in, const Disturbance& d) const;

  // The right-hand side above (theta' in .theta).
  State derivative(const State& x, const Held& h) const;

  // One step of length dt: `substeps` classical RK4 steps.
  State step(const State& x, const Input& in, const Disturbance& d, double dt, int substeps) const;

  TyreForces tyre_forces(const State& x, const Input& in) const;

  // The accelerations (u', v', omega') of the body, whatever frame the
  // position is kept in (shared with the Cartesian check in the tests).
  void body_accelerations(double u, double v, double omega, const Held& h, double& u_dot,
                          double& v_dot, double& omega_dot) const;

 private:
  VehicleParams p_;
  double f_z1_, f_z2_;
};

}  // namespace rl::vehicle
