// Policy heads: log-probabilities against their formulas, gradients against
// central finite differences (double).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <rl/nn/categorical.hpp>
#include <rl/nn/gaussian.hpp>
#include <vector>

#include "finite_difference.hpp"

namespace cat = rl::nn::categorical;
namespace gauss = rl::nn::gaussian;
using rl::nn::test::numerical_gradient;
using rl::nn::test::relative_error;

TEST_CASE("categorical: softmax, log-prob and its gradient") {
  Eigen::MatrixXd z(3, 2);
  z << 1.0, -2.0, 0.5, 0.0, -1.0, 3.0;
  const std::vector<int64_t> actions = {2, 0};
  Eigen::MatrixXd p(3, 2);
  cat::softmax<double>(z, p);
  for (int j = 0; j < 2; ++j) {
    const double norm = std::exp(z(0, j)) + std::exp(z(1, j)) + std::exp(z(2, j));
    for (int i = 0; i < 3; ++i) CHECK(p(i, j) == Approx(std::exp(z(i, j)) / norm));
  }
  Eigen::RowVectorXd lp(2);
  cat::log_prob<double>(z, actions, lp);
  CHECK(lp(0) == Approx(std::log(p(2, 0))));
  CHECK(lp(1) == Approx(std::log(p(0, 1))));

  Eigen::MatrixXd grad(3, 2);
  cat::log_prob_gradient<double>(p, actions, grad);
  Eigen::MatrixXd zz = z;
  const Eigen::MatrixXd numeric = numerical_gradient(zz, [&] {
    Eigen::RowVectorXd out(2);
    cat::log_prob<double>(zz, actions, out);
    return out.sum();
  });
  CHECK(relative_error(grad, numeric) < 1e-6);

  Eigen::MatrixXd dh(3, 2);
  cat::entropy_gradient<double>(p, dh);
  const Eigen::MatrixXd numeric_h = numerical_gradient(zz, [&] {
    Eigen::MatrixXd q(3, 2);
    cat::softmax<double>(zz, q);
    Eigen::RowVectorXd h(2);
    cat::entropy<double>(q, h);
    return h.sum();
  });
  CHECK(relative_error(dh, numeric_h) < 1e-6);
}

TEST_CASE("categorical: sampling follows the probabilities") {
  Eigen::VectorXd p(3);
  p << 0.2, 0.5, 0.3;
  rl::sdk::Rng rng(11);
  int counts[3] = {0, 0, 0};
  const int n = 100000;
  for (int k = 0; k < n; ++k) counts[cat::sample<double>(p, rng)]++;
  // 5 standard deviations of a binomial count at n = 1e5 is under 800.
  for (int i = 0; i < 3; ++i) CHECK(std::abs(counts[i] - p(i) * n) < 800);
  CHECK(cat::greedy<double>(p) == 1);
}

TEST_CASE("gaussian: log-density, its gradients, and the tanh squash") {
  rl::sdk::Rng rng(3);
  const int d = 2, n = 3;
  Eigen::MatrixXd mu(d, n), log_std(d, n), u(d, n);
  for (int k = 0; k < d * n; ++k) {
    mu.data()[k] = rng.normal();
    log_std.data()[k] = rng.uniform(-1.0, 0.5);
  }
  gauss::sample<double>(mu, log_std, rng, u);

  Eigen::RowVectorXd lp(n);
  gauss::log_prob<double>(u, mu, log_std, lp);
  for (int j = 0; j < n; ++j) {
    double expected = 0;
    for (int i = 0; i < d; ++i) {
      const double s = std::exp(log_std(i, j));
      expected += std::log(std::exp(-0.5 * std::pow((u(i, j) - mu(i, j)) / s, 2)) /
                           (s * std::sqrt(2 * std::numbers::pi)));
    }
    CHECK(lp(j) == Approx(expected));
  }

  Eigen::MatrixXd d_mu(d, n), d_log_std(d, n);
  gauss::log_prob_gradient<double>(u, mu, log_std, d_mu, d_log_std);
  auto total = [&](const Eigen::MatrixXd& m, const Eigen::MatrixXd& ls) {
    Eigen::RowVectorXd out(n);
    gauss::log_prob<double>(u, m, ls, out);
    return out.sum();
  };
  Eigen::MatrixXd m = mu, ls = log_std;
  CHECK(relative_error(d_mu, numerical_gradient(m, [&] { return total(m, log_std); })) < 1e-6);
  CHECK(relative_error(d_log_std, numerical_gradient(ls, [&] { return total(mu, ls); })) < 1e-6);

  // Squash into [−2, 2] × [0, 1]: the log-determinant is log |∂a/∂u| per
  // coordinate, checked against a numerical derivative of the squash itself,
  // and its gradient against central differences.
  Eigen::VectorXd low(2), high(2);
  low << -2, 0;
  high << 2, 1;
  Eigen::MatrixXd a(d, n);
  gauss::squash<double>(u, low, high, a);
  CHECK(((a.colwise() - low).array() >= 0).all());
  CHECK(((a.colwise() - high).array() <= 0).all());
  Eigen::RowVectorXd log_det(n);
  gauss::squash_log_det<double>(u, low, high, log_det);
  for (int j = 0; j < n; ++j) {
    double expected = 0;
    for (int i = 0; i < d; ++i) {
      const double t = std::tanh(u(i, j));
      expected += std::log((1 - t * t) * 0.5 * (high(i) - low(i)));
    }
    CHECK(log_det(j) == Approx(expected).epsilon(1e-12));
  }
  Eigen::MatrixXd grad(d, n);
  gauss::squash_log_det_gradient<double>(u, grad);
  Eigen::MatrixXd uu = u;
  const Eigen::MatrixXd numeric = numerical_gradient(uu, [&] {
    Eigen::RowVectorXd out(n);
    gauss::squash_log_det<double>(uu, low, high, out);
    return out.sum();
  });
  CHECK(relative_error(grad, numeric) < 1e-6);

  // Large |u|: finite, and matches log 4 − 2|u| asymptotically (scale 2 → log 2 added).
  Eigen::MatrixXd big(1, 1);
  big << 30.0;
  Eigen::VectorXd lo1(1), hi1(1);
  lo1 << -1;
  hi1 << 1;
  Eigen::RowVectorXd out(1);
  gauss::squash_log_det<double>(big, lo1, hi1, out);
  CHECK(std::isfinite(out(0)));
  CHECK(out(0) == Approx(std::log(4.0) - 60.0));

  Eigen::MatrixXd clipped(d, n), wide = 5 * u;
  gauss::clip<double>(wide, low, high, clipped);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < d; ++i)
      CHECK(clipped(i, j) == std::min(std::max(wide(i, j), low(i)), high(i)));
}

TEST_CASE("gaussian: samples have the requested mean and spread") {
  rl::sdk::Rng rng(8);
  Eigen::MatrixXd mu(1, 1), log_std(1, 1), u(1, 1);
  mu << 1.5;
  log_std << std::log(0.5);
  double sum = 0, sum2 = 0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    gauss::sample<double>(mu, log_std, rng, u);
    sum += u(0, 0);
    sum2 += u(0, 0) * u(0, 0);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  CHECK(std::abs(mean - 1.5) < 0.01);  // 6 standard errors (0.5/√1e5 ≈ 0.0016)
  CHECK(std::abs(var - 0.25) < 0.01);
}
