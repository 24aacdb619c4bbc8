#include <cmath>
#include <rl/sdk/error.hpp>
#include <string>
#include <vehicle/steady_state.hpp>

namespace rl::vehicle {

namespace {

// The state and input that the unknowns (v, delta) imply on the circle.
SteadyState candidate(const VehicleParams& p, double v, double delta) {
  SteadyState s;
  s.x.u = p.u_exp;
  s.x.v = v;
  s.x.psi = -std::atan(v / p.u_exp);
  s.x.omega = std::hypot(p.u_exp, v) / p.radius;
  s.input.delta = delta;
  s.input.a_x = -v * s.x.omega;
  return s;
}

// (v', omega') at the candidate: both vanish at the steady state.
void residual(const BicycleModel& model, double v, double delta, double r[2]) {
  const SteadyState s = candidate(model.params(), v, delta);
  const State dx = model.derivative(s.x, model.hold(s.input, {}));
  r[0] = dx.v;
  r[1] = dx.omega;
}

std::string where(const VehicleParams& p) {
  return "radius = " + std::to_string(p.radius) + " m and u_exp = " + std::to_string(p.u_exp) +
         " m/s";
}

}  // namespace

SteadyState solve_steady_state(const VehicleParams& p) {
  const BicycleModel model(p);
  // Start from kinematic (Ackermann) steering: delta = (a + b) / radius.
  double v = 0.0, delta = (p.a + p.b) / p.radius;
  double r[2];
  residual(model, v, delta, r);
  for (int iter = 0; iter < 100 && std::hypot(r[0], r[1]) > 1e-12; ++iter) {
    // Newton step with a forward-difference Jacobian.
    const double h = 1e-7;
    double rv[2], rd[2];
    residual(model, v + h, delta, rv);
    residual(model, v, delta + h, rd);
    const double j00 = (rv[0] - r[0]) / h, j01 = (rd[0] - r[0]) / h;
    const double j10 = (rv[1] - r[1]) / h, j11 = (rd[1] - r[1]) / h;
    const double det = j00 * j11 - j01 * j10;
    if (!(std::abs(det) > 0.0)) break;
    v -= (j11 * r[0] - j01 * r[1]) / det;
    delta -= (-j10 * r[0] + j00 * r[1]) / det;
    residual(model, v, delta, r);
  }
  if (!(std::hypot(r[0], r[1]) <= 1e-9) || !std::isfinite(v) || !std::isfinite(delta))
    throw sdk::invalid_argument("no steady-state cornering at " + where(p) +
                                ": the tyres cannot hold the car on this circle at this speed; "
                                "choose a larger radius or a lower u_exp");
  const SteadyState s = candidate(p, v, delta);
  if (std::abs(s.input.delta) > p.max_steer())
    throw sdk::invalid_argument("steady-state cornering at " + where(p) +
                                " needs a steering angle of " +
                                std::to_string(s.input.delta * 180.0 / 3.14159265358979323846) +
                                " degrees, beyond max_steer; raise max_steer or the radius");
  if (std::abs(s.input.a_x) > p.max_accel)
    throw sdk::invalid_argument("steady-state cornering at " + where(p) + " needs a_x = " +
                                std::to_string(s.input.a_x) + " m/s^2, beyond max_accel");
  return s;
}

}  // namespace rl::vehicle
