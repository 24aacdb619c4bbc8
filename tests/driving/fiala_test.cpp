// The Fiala tyre: linear at small slip, saturated beyond alpha_max, odd,
// continuous; and the combined-slip friction.
#include <catch2/catch.hpp>
#include <cmath>
#include <rl/sdk/random.hpp>
#include <vehicle/bicycle_model.hpp>
#include <vehicle/fiala.hpp>

using namespace rl::vehicle;

namespace {
constexpr double kC = 88000.0;
const double kFriction = 1.0 * 1500.0 * 9.81 * 1.40 / 2.54;  // mu F_Z1 of the default car
}  // namespace

TEST_CASE("Fiala: slope -C at small slip") {
  for (double alpha : {1e-7, 1e-6, -1e-6}) {
    const double slope = fiala_force(kC, kFriction, alpha) / alpha;
    REQUIRE(slope == Approx(-kC).epsilon(1e-4));
  }
  // The finite-difference slope at zero, too.
  const double h = 1e-8;
  REQUIRE((fiala_force(kC, kFriction, h) - fiala_force(kC, kFriction, -h)) / (2 * h) ==
          Approx(-kC).epsilon(1e-6));
}

TEST_CASE("Fiala: saturation at mu' F_Z exactly from alpha_max on") {
  const double alpha_max = fiala_alpha_max(kC, kFriction);
  REQUIRE(alpha_max == Approx(std::atan(3.0 * kFriction / kC)));
  for (double k : {1.0 + 1e-9, 1.01, 1.5, 3.0}) {
    const double alpha = std::min(k * alpha_max, 1.5);
    REQUIRE(fiala_force(kC, kFriction, alpha) == -kFriction);
    REQUIRE(fiala_force(kC, kFriction, -alpha) == kFriction);
  }
  // Below alpha_max the force is strictly smaller in size and grows with slip.
  double previous = 0.0;
  for (int i = 1; i < 1000; ++i) {
    const double f = -fiala_force(kC, kFriction, alpha_max * i / 1000.0);
    REQUIRE(f < kFriction);
    REQUIRE(f > previous);
    previous = f;
  }
  // Beyond pi/2 (sliding backwards) it stays saturated.
  REQUIRE(fiala_force(kC, kFriction, 2.0) == -kFriction);
}

TEST_CASE("Fiala: odd symmetry") {
  for (int i = 0; i <= 200; ++i) {
    const double alpha = 0.004 * i;
    REQUIRE(fiala_force(kC, kFriction, -alpha) == -fiala_force(kC, kFriction, alpha));
  }
}

TEST_CASE("Fiala: continuous at alpha_max, with zero slope there") {
  const double alpha_max = fiala_alpha_max(kC, kFriction);
  const double eps = 1e-7;
  const double below = fiala_force(kC, kFriction, alpha_max - eps);
  const double above = fiala_force(kC, kFriction, alpha_max + eps);
  REQUIRE(std::abs(below - above) < 1e-6 * kFriction);
  REQUIRE(fiala_force(kC, kFriction, alpha_max) == Approx(-kFriction).epsilon(1e-12));
  // The cubic meets the plateau tangentially.
  const double d = 1e-4;
  const double slope =
      (fiala_force(kC, kFriction, alpha_max) - fiala_force(kC, kFriction, alpha_max - d)) / d;
  REQUIRE(std::abs(slope) < 1e-3 * kC);
}

TEST_CASE("Fiala: no friction, no force") { REQUIRE(fiala_force(kC, 0.0, 0.1) == 0.0); }

TEST_CASE("Combined slip: available friction sqrt((mu F_Z)^2 - F_X^2)") {
  REQUIRE(available_friction(1.0, 8000.0, 0.0) == 8000.0);
  REQUIRE(available_friction(0.8, 8000.0, 3840.0) ==
          Approx(std::sqrt(6400.0 * 6400.0 - 3840.0 * 3840.0)));
  REQUIRE(available_friction(1.0, 8000.0, 8000.0) == 0.0);
  REQUIRE(available_friction(1.0, 8000.0, -9000.0) == 0.0);

  // The model uses each axle's share of m a_x by static load.
  VehicleParams p = kVehicleSchema.defaults();
  const BicycleModel model(p);
  const auto held = model.hold({0.0, 1.0}, {});
  const double f_z1 = p.f_z1(), f_x1 = p.m * 1.0 * p.b / (p.a + p.b);
  REQUIRE(held.friction_1 == Approx(std::sqrt(f_z1 * f_z1 - f_x1 * f_x1)));
  p.combined_slip = false;
  REQUIRE(BicycleModel(p).hold({0.0, 1.0}, {}).friction_1 == Approx(p.f_z1()));
}

TEST_CASE("Bicycle model: the front slip via tan(atan(z) - delta) agrees with atan") {
  const VehicleParams p = kVehicleSchema.defaults();
  const BicycleModel model(p);
  rl::sdk::Rng rng(5);
  for (int i = 0; i < 1000; ++i) {
    const State x{0.0, 0.0, rng.uniform(10, 20), rng.uniform(-2, 2), rng.uniform(-0.6, 0.6), 0.0};
    const Input in{rng.uniform(-0.35, 0.35), rng.uniform(-1, 1)};
    const TyreForces t = model.tyre_forces(x, in);
    const auto held = model.hold(in, {});
    double u_dot, v_dot, omega_dot;
    model.body_accelerations(x.u, x.v, x.omega, held, u_dot, v_dot, omega_dot);
    const double front = t.f_y1 * std::cos(in.delta);
    REQUIRE(v_dot == Approx((front + t.f_y2) / p.m - x.u * x.omega).margin(1e-9));
    REQUIRE(omega_dot == Approx((p.a * front - p.b * t.f_y2) / p.i_zz).margin(1e-9));
    REQUIRE(u_dot == Approx(in.a_x + x.v * x.omega));
  }
}
