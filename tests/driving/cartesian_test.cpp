// The curvilinear state agrees with a Cartesian (X, Y, heading) integration of
// the same body run beside it.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <rl/sdk/random.hpp>
#include <vehicle/bicycle_model.hpp>
#include <vehicle/steady_state.hpp>

using namespace rl::vehicle;

namespace {

// Position in the plane (road centre at the origin), heading phi of the
// body's x axis, and the same body velocities.
struct Cartesian {
  double x, y, phi, u, v, omega;
};

Cartesian derivative(const BicycleModel& model, const Cartesian& s, const BicycleModel::Held& h) {
  Cartesian d;
  d.x = s.u * std::cos(s.phi) - s.v * std::sin(s.phi);
  d.y = s.u * std::sin(s.phi) + s.v * std::cos(s.phi);
  d.phi = s.omega;
  model.body_accelerations(s.u, s.v, s.omega, h, d.u, d.v, d.omega);
  return d;
}

Cartesian add(const Cartesian& s, double k, const Cartesian& d) {
  return {s.x + k * d.x, s.y + k * d.y, s.phi + k * d.phi,
          s.u + k * d.u, s.v + k * d.v, s.omega + k * d.omega};
}

Cartesian rk4(const BicycleModel& model, Cartesian s, const BicycleModel::Held& h, double dt,
              int substeps) {
  const double step = dt / substeps;
  for (int i = 0; i < substeps; ++i) {
    const Cartesian k1 = derivative(model, s, h);
    const Cartesian k2 = derivative(model, add(s, 0.5 * step, k1), h);
    const Cartesian k3 = derivative(model, add(s, 0.5 * step, k2), h);
    const Cartesian k4 = derivative(model, add(s, step, k3), h);
    s = add(s, step / 6.0, k1);
    s = add(s, step / 3.0, k2);
    s = add(s, step / 3.0, k3);
    s = add(s, step / 6.0, k4);
  }
  return s;
}

double wrap(double angle) { return std::remainder(angle, 2.0 * std::numbers::pi); }

}  // namespace

TEST_CASE("Curvilinear and Cartesian integrations of the same drive agree") {
  const VehicleParams p = kVehicleSchema.defaults();
  const BicycleModel model(p);
  const SteadyState ss = solve_steady_state(p);
  rl::sdk::Rng rng(11);

  // Start off the centre line, heading slightly inward, at (radius + d_rho, 0):
  // the road's tangent there points along +Y (counter-clockwise).
  State c{1.2, 0.08, p.u_exp + 0.5, 0.1, 0.05, 0.0};
  Cartesian k{p.radius + c.d_rho, 0.0, 0.5 * std::numbers::pi + c.psi, c.u, c.v, c.omega};
  double theta_cartesian = 0.0, max_gap_rho = 0, max_gap_psi = 0, max_gap_theta = 0;
  for (int step = 0; step < 600; ++step) {  // 30 s: more than a full lap's half
    // A wavy steer around the steady state, plus disturbances, held for the step.
    const Input in{ss.input.delta * (1.0 + 0.5 * std::sin(0.05 * step)) + 0.01 * rng.normal(),
                   0.3 * std::sin(0.02 * step)};
    const Disturbance d{200.0 * rng.normal(), 0.05 * rng.normal()};
    c = model.step(c, in, d, p.dt, 4);
    const double previous_angle = std::atan2(k.y, k.x);
    k = rk4(model, k, model.hold(in, d), p.dt, 4);
    theta_cartesian += wrap(std::atan2(k.y, k.x) - previous_angle);

    const double rho = std::hypot(k.x, k.y);
    const double psi = wrap(k.phi - theta_cartesian - 0.5 * std::numbers::pi);
    max_gap_rho = std::max(max_gap_rho, std::abs(rho - p.radius - c.d_rho));
    max_gap_psi = std::max(max_gap_psi, std::abs(psi - c.psi));
    max_gap_theta = std::max(max_gap_theta, std::abs(theta_cartesian - c.theta));
    REQUIRE(std::abs(c.u - k.u) < 1e-9);
    REQUIRE(std::abs(c.v - k.v) < 1e-6);
  }
  INFO("largest gaps: rho " << max_gap_rho << " m, psi " << max_gap_psi << " rad, theta "
                            << max_gap_theta << " rad");
  REQUIRE(c.theta > 3.0);  // it really drove around
  REQUIRE(max_gap_rho < 1e-6);
  REQUIRE(max_gap_psi < 1e-7);
  REQUIRE(max_gap_theta < 1e-7);
}
