// The discrete-time Riccati solver.
#include "riccati.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>

using rl::lqr::solve_dare;

TEST_CASE("Riccati: a scalar system matches the closed form") {
  // p = q + a^2 p - a^2 b^2 p^2 / (r + b^2 p)  <=>
  // b^2 p^2 + (r - a^2 r - q b^2) p - q r = 0, the positive root.
  const double a = 1.05, b = 0.3, q = 2.0, r = 0.5;
  Eigen::MatrixXd A(1, 1), B(1, 1), Q(1, 1), R(1, 1);
  A << a;
  B << b;
  Q << q;
  R << r;
  const auto s = solve_dare(A, B, Q, R);
  const double qa = b * b, qb = r - a * a * r - q * b * b, qc = -q * r;
  const double p = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  REQUIRE(s.p(0, 0) == Approx(p).epsilon(1e-10));
  REQUIRE(s.k(0, 0) == Approx(b * p * a / (r + b * b * p)).epsilon(1e-10));
  REQUIRE(std::abs(a - b * s.k(0, 0)) < 1.0);
}

TEST_CASE("Riccati: a double integrator solves the equation and is stabilised") {
  const double dt = 0.1;
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, dt, 0, 1;
  B << 0.5 * dt * dt, dt;
  const Eigen::MatrixXd Q = Eigen::Vector2d(1.0, 0.1).asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(1, 1) * 0.01;
  const auto s = solve_dare(A, B, Q, R);
  const Eigen::MatrixXd& P = s.p;
  const Eigen::MatrixXd residual =
      Q + A.transpose() * P * A -
      A.transpose() * P * B * (R + B.transpose() * P * B).inverse() * B.transpose() * P * A - P;
  REQUIRE(residual.cwiseAbs().maxCoeff() < 1e-9 * P.cwiseAbs().maxCoeff());
  REQUIRE((P - P.transpose()).cwiseAbs().maxCoeff() == 0.0);
  REQUIRE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff() > 0.0);
  const Eigen::MatrixXd closed = A - B * s.k;
  REQUIRE(closed.eigenvalues().cwiseAbs().maxCoeff() < 1.0);
}

TEST_CASE("Riccati: an unstabilisable system is reported") {
  Eigen::MatrixXd A(1, 1), B(1, 1), Q(1, 1), R(1, 1);
  A << 1.1;
  B << 0.0;  // no control over an unstable mode
  Q << 1;
  R << 1;
  REQUIRE_THROWS_WITH(solve_dare(A, B, Q, R, 1e-12, 10000), Catch::Contains("did not converge"));
}
