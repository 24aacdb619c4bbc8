// The policy's surrogate-loss gradient against central finite differences,
// its action choice, and its samples.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <rl/nn/categorical.hpp>
#include <rl/nn/gaussian.hpp>
#include <rl/pg/stochastic_policy.hpp>
#include <vector>

using rl::pg::Mat;
using rl::pg::StochasticPolicy;
using rl::pg::Vec;

namespace {

// L(θ) = −(1/n) Σ_j w_j log π(a_j|s_j) − β (1/n) Σ_j H_j, evaluated from the
// network's outputs with the head's formulas.
double surrogate(StochasticPolicy& pi, const Mat& S, const Mat& A, const std::vector<double>& w,
                 double beta) {
  const auto n = S.cols();
  const Mat z = pi.network().forward(S);
  rl::nn::RowVector<double> lp(n), h(n);
  if (pi.discrete()) {
    std::vector<int64_t> idx;
    for (int j = 0; j < n; ++j) idx.push_back(static_cast<int64_t>(A(0, j)));
    Mat p(z.rows(), n);
    rl::nn::categorical::softmax<double>(z, p);
    rl::nn::categorical::log_prob<double>(z, idx, lp);
    rl::nn::categorical::entropy<double>(p, h);
  } else {
    const Mat ls = pi.log_std().replicate(1, n);
    rl::nn::gaussian::log_prob<double>(A, z, ls, lp);
    rl::nn::gaussian::entropy<double>(ls, h);
  }
  double L = 0;
  for (int j = 0; j < n; ++j) L += (-w[j] * lp(j) - beta * h(j)) / static_cast<double>(n);
  return L;
}

// Relative error of the update's gradient against finite differences of L.
// `make` builds the same policy twice (same seed): one takes the step and
// reports its gradient at the start, the other is probed untouched.
template <class Make>
double gradient_error(Make make, const Mat& S, const Mat& A, const std::vector<double>& w,
                      double beta) {
  StochasticPolicy stepped = make(), probed = make();
  stepped.update(S, A, w, beta);
  const Vec g = stepped.network().gradients();
  auto& theta = probed.network().parameters();
  const double h = 1e-6;
  double num = 0, den = 0;
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    const double t = theta(i);
    theta(i) = t + h;
    const double up = surrogate(probed, S, A, w, beta);
    theta(i) = t - h;
    const double down = surrogate(probed, S, A, w, beta);
    theta(i) = t;
    const double fd = (up - down) / (2 * h);
    num += (fd - g(i)) * (fd - g(i));
    den += fd * fd + g(i) * g(i);
  }
  return std::sqrt(num / den);
}

}  // namespace

TEST_CASE("stochastic policy: softmax surrogate gradient matches finite differences") {
  auto make = [] {
    rl::sdk::Rng init(3);
    return StochasticPolicy(rl::sdk::Space::box(3, -5, 5), rl::sdk::Space::discrete(4), {8, 6},
                            rl::nn::Activation::tanh, 1e-3, rl::pg::StepRule::adam, 0.0, init);
  };
  rl::sdk::Rng rng(30);
  Mat S(3, 5), A(1, 5);
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 3; ++i) S(i, j) = rng.uniform(-1, 1);
    A(0, j) = static_cast<double>(j % 4);
  }
  const std::vector<double> w = {1.5, -0.7, 2.0, 0.3, -1.1};
  REQUIRE(gradient_error(make, S, A, w, 0.0) < 1e-6);
  REQUIRE(gradient_error(make, S, A, w, 0.05) < 1e-6);
}

TEST_CASE("stochastic policy: Gaussian surrogate gradient matches finite differences") {
  auto make = [] {
    rl::sdk::Rng init(4);
    return StochasticPolicy(rl::sdk::Space::box(2, -5, 5), rl::sdk::Space::box(2, -1, 1), {7},
                            rl::nn::Activation::tanh, 1e-3, rl::pg::StepRule::adam, -0.3, init);
  };
  rl::sdk::Rng rng(40);
  Mat S(2, 4), A(2, 4);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 2; ++i) {
      S(i, j) = rng.uniform(-1, 1);
      A(i, j) = rng.uniform(-1.5, 1.5);  // raw samples may lie outside the box
    }
  const std::vector<double> w = {0.4, -1.2, 0.9, 2.2};
  REQUIRE(gradient_error(make, S, A, w, 0.0) < 1e-6);
  REQUIRE(gradient_error(make, S, A, w, 0.2) < 1e-6);
}

TEST_CASE("stochastic policy: Gaussian log-std gradient matches finite differences") {
  // The step reports ∂L/∂log σ at the start; L is probed by finite
  // differences in log σ with μ taken from the network before the step.
  rl::sdk::Rng rng(5);
  StochasticPolicy pi(rl::sdk::Space::box(2, -5, 5), rl::sdk::Space::box(2, -1, 1), {5},
                      rl::nn::Activation::relu, 1e-3, rl::pg::StepRule::adam, 0.2, rng);
  Mat S(2, 3), A(2, 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 2; ++i) {
      S(i, j) = rng.uniform(-1, 1);
      A(i, j) = rng.uniform(-1, 1);
    }
  const std::vector<double> w = {1.0, -0.5, 0.8};
  const double beta = 0.1;
  const Mat mu = pi.network().forward(S);
  const Vec ls0 = pi.log_std();
  pi.update(S, A, w, beta);
  const Vec g = pi.log_std_gradient();
  auto L = [&](const Vec& ls) {
    const Mat lsm = ls.replicate(1, 3);
    rl::nn::RowVector<double> lp(3), h(3);
    rl::nn::gaussian::log_prob<double>(A, mu, lsm, lp);
    rl::nn::gaussian::entropy<double>(lsm, h);
    double total = 0;
    for (int j = 0; j < 3; ++j) total += (-w[j] * lp(j) - beta * h(j)) / 3.0;
    return total;
  };
  for (int i = 0; i < 2; ++i) {
    Vec up = ls0, down = ls0;
    up(i) += 1e-6;
    down(i) -= 1e-6;
    REQUIRE(g(i) == Approx((L(up) - L(down)) / 2e-6).epsilon(1e-6));
  }
}

TEST_CASE("stochastic policy: greedy picks the most probable action, samples follow pi") {
  rl::sdk::Rng rng(6);
  StochasticPolicy pi(rl::sdk::Space::box(2, -5, 5), rl::sdk::Space::discrete(3), {4},
                      rl::nn::Activation::tanh, 1e-3, rl::pg::StepRule::adam, 0.0, rng);
  const std::vector<double> s = {0.3, -0.8};
  const Vec p = pi.probabilities(s);
  Eigen::Index best;
  p.maxCoeff(&best);
  double raw[1], a[1];
  pi.act(s, false, rng, raw, a);
  REQUIRE(a[0] == static_cast<double>(best));
  int counts[3] = {0, 0, 0};
  const int n = 30000;
  for (int k = 0; k < n; ++k) {
    pi.act(s, true, rng, raw, a);
    counts[static_cast<int>(a[0])]++;
  }
  for (int i = 0; i < 3; ++i) REQUIRE(counts[i] / double(n) == Approx(p(i)).margin(0.015));
}

TEST_CASE("stochastic policy: box actions are clipped, log pi uses the raw sample") {
  rl::sdk::Rng rng(7);
  StochasticPolicy pi(rl::sdk::Space::box(1, -5, 5), rl::sdk::Space::box(1, -0.1, 0.1), {},
                      rl::nn::Activation::tanh, 1e-3, rl::pg::StepRule::adam, 1.0,
                      rng);  // σ = e ≫ the box
  const std::vector<double> s = {0.5};
  int outside = 0;
  for (int k = 0; k < 200; ++k) {
    double raw[1], a[1];
    pi.act(s, true, rng, raw, a);
    REQUIRE(a[0] >= -0.1);
    REQUIRE(a[0] <= 0.1);
    REQUIRE(a[0] == std::clamp(raw[0], -0.1, 0.1));
    if (std::abs(raw[0]) > 0.1) ++outside;
  }
  REQUIRE(outside > 100);
}
