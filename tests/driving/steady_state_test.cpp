// Steady-state cornering and the linearisation around it.
#include <catch2/catch.hpp>
#include <cmath>
#include <rl/sdk/error.hpp>
#include <vehicle/linearise.hpp>
#include <vehicle/steady_state.hpp>

using namespace rl::vehicle;

TEST_CASE("Steady state: every derivative but theta' vanishes and omega follows the road") {
  const VehicleParams p = kVehicleSchema.defaults();
  const SteadyState ss = solve_steady_state(p);
  const BicycleModel model(p);
  const State dx = model.derivative(ss.x, model.hold(ss.input, {}));
  CHECK(std::abs(dx.d_rho) < 1e-12);
  CHECK(std::abs(dx.psi) < 1e-12);
  CHECK(std::abs(dx.u) < 1e-12);
  CHECK(std::abs(dx.v) < 1e-9);
  CHECK(std::abs(dx.omega) < 1e-9);
  const double rho = p.radius + ss.x.d_rho;
  REQUIRE(ss.x.omega ==
          Approx((ss.x.u * std::cos(ss.x.psi) - ss.x.v * std::sin(ss.x.psi)) / rho).epsilon(1e-14));
  REQUIRE(ss.x.u == p.u_exp);
  REQUIRE(ss.x.d_rho == 0.0);
}

TEST_CASE("Steady state: close to the linear-tyre understeer formula") {
  // delta = L/R + K_us a_y with K_us = m/L (b/C_1 - a/C_2) for linear tyres
  // (Gillespie, Fundamentals of Vehicle Dynamics, eq. 6-15); Fiala at this
  // small slip is within a few per cent of linear.
  const VehicleParams p = kVehicleSchema.defaults();
  const SteadyState ss = solve_steady_state(p);
  const double l = p.a + p.b, a_y = p.u_exp * p.u_exp / p.radius;
  const double k_us = p.m / l * (p.b / p.c_1 - p.a / p.c_2);
  REQUIRE(ss.input.delta == Approx(l / p.radius + k_us * a_y).epsilon(0.03));
  REQUIRE(ss.input.delta > l / p.radius);  // this car understeers
  // Lateral speed balances the rear slip: alpha_2 = (v - b omega)/u < 0.
  REQUIRE(ss.x.v - p.b * ss.x.omega < 0.0);
}

TEST_CASE("Steady state: started there, noise off, steer held, it stays for 20 s") {
  const VehicleParams p = kVehicleSchema.defaults();
  const SteadyState ss = solve_steady_state(p);
  const BicycleModel model(p);
  State x = ss.x;
  double max_drift_rho = 0, max_drift_psi = 0, max_omega_gap = 0;
  const int steps = static_cast<int>(std::lround(20.0 / p.dt));
  for (int k = 0; k < steps; ++k) {
    x = model.step(x, ss.input, {}, p.dt, 4);
    max_drift_rho = std::max(max_drift_rho, std::abs(x.d_rho - ss.x.d_rho));
    max_drift_psi = std::max(max_drift_psi, std::abs(x.psi - ss.x.psi));
    const double road_rate = (x.u * std::cos(x.psi) - x.v * std::sin(x.psi)) / (p.radius + x.d_rho);
    max_omega_gap = std::max(max_omega_gap, std::abs(x.omega - road_rate));
  }
  INFO("drift over 20 s: rho " << max_drift_rho << " m, psi " << max_drift_psi << " rad");
  REQUIRE(max_drift_rho < 0.01);
  REQUIRE(max_drift_psi < 1e-6);
  REQUIRE(max_omega_gap < 1e-9);
  // It went once around about a third of the circle: theta = omega t.
  REQUIRE(x.theta == Approx(ss.x.omega * 20.0).epsilon(1e-9));
}

TEST_CASE("Steady state: impossible corners are reported by parameter") {
  VehicleParams p = kVehicleSchema.defaults();
  p.radius = 10.0;  // a_y = 22.5 m/s^2 > mu g
  REQUIRE_THROWS_WITH(solve_steady_state(p), Catch::Contains("radius") && Catch::Contains("u_exp"));
  VehicleParams q = kVehicleSchema.defaults();
  q.max_steer_deg = 0.5;  // half a degree cannot turn a 100 m circle
  REQUIRE_THROWS_WITH(solve_steady_state(q), Catch::Contains("max_steer"));
}

TEST_CASE("Linearisation: the discrete model predicts the nonlinear RK4 step") {
  const VehicleParams p = kVehicleSchema.defaults();
  const SteadyState ss = solve_steady_state(p);
  const LinearModel d = discretise(linearise(p, ss), p.dt);
  const BicycleModel model(p);
  const Vector5 z_ss = observation_of(ss.x, p);
  for (double eps : {1e-3, 1e-4}) {
    Vector5 dz;
    dz << 0.5, -0.2, 0.7, 0.3, -0.4;
    dz *= eps;
    const Eigen::Vector2d dw(0.3 * eps, -0.5 * eps);
    State x = ss.x;
    x.d_rho += dz(0);
    x.psi += dz(1);
    x.u += dz(2);
    x.v += dz(3);
    x.omega += dz(4);
    const State next = model.step(x, {ss.input.delta + dw(0), ss.input.a_x + dw(1)}, {}, p.dt, 4);
    const Vector5 predicted = z_ss + d.a * dz + d.b * dw;
    const double error = (observation_of(next, p) - predicted).cwiseAbs().maxCoeff();
    INFO("eps " << eps << " error " << error);
    // Second order in eps: the linear terms are right.
    REQUIRE(error < 20.0 * eps * eps);
  }
}
