// LSTD (batch and incremental, S&B §9.8), semi-gradient TD(0) and gradient
// MC (S&B §9.3) on the 19-state random walk with a fixed feature matrix,
// against the solutions computed from the model:
//   TD fixed point  w_TD = A⁻¹ b,  A = Xᵀ D (I − γP) X,  b = Xᵀ D r̄  (S&B eq. 9.12)
//   MC solution     w_MC = argmin VE = (Xᵀ D X)⁻¹ Xᵀ D v_π          (S&B eq. 9.1)
// with D = diag(η), η the expected visits per episode (the on-policy
// distribution up to normalisation, which cancels).
#include <catch2/catch.hpp>
#include <cmath>
#include <rl/features/batch_lstd.hpp>
#include <rl/features/box_normalizer.hpp>
#include <rl/features/fourier_basis.hpp>
#include <rl/features/gradient_mc.hpp>
#include <rl/features/incremental_lstd.hpp>
#include <rl/features/semi_gradient_td0.hpp>

#include "random_walk.hpp"

using namespace rl::features;
using rl::test::RandomWalk;

namespace {

constexpr double gamma_ = 1.0;

// Fourier cosine features of order 3 over s/18 (d = 4): they cannot represent
// the linear true values exactly, so w_TD and w_MC differ.
Eigen::MatrixXd fourier_matrix() {
  const FourierBasis basis(BoxNormalizer({0.0}, {18.0}), 3);
  Eigen::MatrixXd X(RandomWalk::states, basis.dimension());
  FeatureVector x;
  for (int s = 0; s < RandomWalk::states; ++s) {
    const double obs[] = {static_cast<double>(s)};
    basis.compute(obs, x);
    X.row(s) = x.dense(basis.dimension()).transpose();
  }
  return X;
}

// State aggregation into 5 groups (states 0–3, 4–7, 8–11, 12–15, 16–18; S&B
// §9.3): so coarse that w_TD and w_MC differ clearly (by ≈ 0.25 RMS).
Eigen::MatrixXd aggregation_matrix() {
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(RandomWalk::states, 5);
  for (int s = 0; s < RandomWalk::states; ++s) X(s, s * 5 / RandomWalk::states) = 1.0;
  return X;
}

Eigen::MatrixXd feature_matrix(int which) {
  return which == 0 ? fourier_matrix() : aggregation_matrix();
}

Eigen::VectorXd td_fixed_point(const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd D = RandomWalk::visits().asDiagonal();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(RandomWalk::states, RandomWalk::states);
  const Eigen::MatrixXd A = X.transpose() * D * (I - gamma_ * RandomWalk::P()) * X;
  const Eigen::VectorXd b = X.transpose() * D * RandomWalk::expected_reward();
  return A.fullPivLu().solve(b);
}

Eigen::VectorXd mc_solution(const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd D = RandomWalk::visits().asDiagonal();
  return (X.transpose() * D * X).fullPivLu().solve(X.transpose() * D * RandomWalk::v_true());
}

// Feeds every transition of the model once, weighted by η(s) p(s' | s): the
// expected update of one episode.
template <class Estimator, class Add>
void feed_expected_episode(const RandomWalk& walk, Estimator& estimator, Add add) {
  const Eigen::VectorXd eta = RandomWalk::visits();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(walk.X.cols());
  for (int s = 0; s < RandomWalk::states; ++s) {
    const Eigen::VectorXd x = walk.X.row(s).transpose();
    for (int step : {-1, +1}) {
      const int s_next = s + step;
      const double weight = eta[s] * 0.5;
      if (s_next < 0)
        add(estimator, x, -1.0, zero, true, weight);
      else if (s_next >= RandomWalk::states)
        add(estimator, x, 1.0, zero, true, weight);
      else
        add(estimator, x, 0.0, Eigen::VectorXd(walk.X.row(s_next).transpose()), false, weight);
    }
  }
}

double rms_value_difference(const Eigen::MatrixXd& X, const Eigen::VectorXd& w1,
                            const Eigen::VectorXd& w2) {
  const Eigen::VectorXd mu = RandomWalk::visits() / RandomWalk::visits().sum();
  const Eigen::VectorXd diff = X * (w1 - w2);
  return std::sqrt(mu.dot(diff.cwiseProduct(diff)));  // √VE-weighted, S&B eq. 9.1
}

Eigen::VectorXd to_eigen(const std::vector<double>& w) {
  return Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
}

}  // namespace

TEST_CASE("random walk model: η sums to the expected episode length, values are linear") {
  // A walk from the middle of 19 states lasts 10 · 10 = 100 steps on average.
  REQUIRE(RandomWalk::visits().sum() == Approx(100.0).epsilon(1e-10));
  // v_π satisfies the Bellman equation v = r̄ + Pv.
  const Eigen::VectorXd v = RandomWalk::v_true();
  REQUIRE((RandomWalk::expected_reward() + RandomWalk::P() * v - v).norm() < 1e-12);
}

TEST_CASE("batch LSTD with the expected transitions equals the model's TD fixed point") {
  const int which = GENERATE(0, 1);  // Fourier order 3, aggregation into 5 groups
  const RandomWalk walk(feature_matrix(which));
  const Eigen::VectorXd w_td = td_fixed_point(walk.X);
  BatchLSTD lstd(walk.X.cols(), 0.0);  // ε = 0: nothing biases the solution
  feed_expected_episode(
      walk, lstd,
      [](BatchLSTD& e, const Eigen::VectorXd& x, double r, const Eigen::VectorXd& xn, bool terminal,
         double weight) { e.add(x, r, xn, terminal, gamma_, weight); });
  const Eigen::VectorXd w = lstd.solve();
  REQUIRE((w - w_td).lpNorm<Eigen::Infinity>() < 1e-8);
  // The features cannot represent v_π: the fixed point is not the truth,
  // and it is not the MC solution either (S&B eq. 9.14's bound allows this).
  REQUIRE((walk.X * w_td - RandomWalk::v_true()).norm() > 1e-3);
  REQUIRE((w_td - mc_solution(walk.X)).norm() > 1e-3);
}

TEST_CASE("incremental LSTD (Sherman–Morrison) equals batch LSTD and the TD fixed point") {
  const int which = GENERATE(0, 1);
  const RandomWalk walk(feature_matrix(which));
  const auto d = walk.X.cols();
  const Eigen::VectorXd w_td = td_fixed_point(walk.X);
  // Â = εI + K·A after K expected episodes: the regulariser's pull on w is
  // of order ε/K · ‖A⁻¹‖, here 1e-6/1e4 — below the 1e-8 tolerance.
  const double epsilon = 1e-6;
  const int K = 10000;
  IncrementalLSTD incremental(walk.X.cols(), epsilon);
  BatchLSTD batch(walk.X.cols(), epsilon);
  for (int k = 0; k < K; ++k) {
    feed_expected_episode(
        walk, incremental,
        [](IncrementalLSTD& e, const Eigen::VectorXd& x, double r, const Eigen::VectorXd& xn,
           bool terminal, double weight) { e.update(x, r, xn, terminal, gamma_, weight); });
    feed_expected_episode(
        walk, batch,
        [](BatchLSTD& e, const Eigen::VectorXd& x, double r, const Eigen::VectorXd& xn,
           bool terminal, double weight) { e.add(x, r, xn, terminal, gamma_, weight); });
  }
  const Eigen::VectorXd w_batch = batch.solve();
  INFO("incremental " << incremental.w().transpose() << "\nbatch " << w_batch.transpose()
                      << "\nw_TD " << w_td.transpose());
  REQUIRE((incremental.w() - w_batch).lpNorm<Eigen::Infinity>() < 1e-8);
  REQUIRE((incremental.w() - w_td).lpNorm<Eigen::Infinity>() < 1e-8);
  REQUIRE((w_batch - w_td).lpNorm<Eigen::Infinity>() < 1e-8);
  // Â⁻¹ really is the inverse of the batch Â.
  REQUIRE((incremental.A_inverse() * batch.A() - Eigen::MatrixXd::Identity(d, d))
              .lpNorm<Eigen::Infinity>() < 1e-8);
}

TEST_CASE("LSTD on sampled episodes: batch and incremental agree, and approach w_TD") {
  const RandomWalk walk(aggregation_matrix());
  const Eigen::VectorXd w_td = td_fixed_point(walk.X);
  IncrementalLSTD incremental(walk.X.cols(), 1e-3);
  BatchLSTD batch(walk.X.cols(), 1e-3);
  rl::sdk::Rng rng(2024);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(walk.X.cols());
  for (int episode = 0; episode < 10000; ++episode) {
    for (const auto& t : RandomWalk::episode(rng)) {
      const Eigen::VectorXd x = walk.X.row(t.s).transpose();
      const Eigen::VectorXd xn =
          t.terminal ? zero : Eigen::VectorXd(walk.X.row(t.s_next).transpose());
      incremental.update(x, t.reward, xn, t.terminal, gamma_);
      batch.add(x, t.reward, xn, t.terminal, gamma_);
    }
  }
  REQUIRE((incremental.w() - batch.solve()).lpNorm<Eigen::Infinity>() < 1e-8);
  // 10,000 episodes (≈ 1,000,000 steps, seed 2024): what remains is sampling
  // error, of order 1/√episodes ≈ 0.01; w_TD is 0.25 from w_MC.
  REQUIRE(rms_value_difference(walk.X, incremental.w(), w_td) < 0.02);
}

TEST_CASE("semi-gradient TD(0) converges near the TD fixed point, gradient MC near w_MC") {
  const RandomWalk walk(aggregation_matrix());
  const Eigen::VectorXd w_td = td_fixed_point(walk.X);
  const Eigen::VectorXd w_mc = mc_solution(walk.X);
  const double gap = rms_value_difference(walk.X, w_td, w_mc);
  INFO("RMS gap between the TD fixed point and the MC solution: " << gap);
  REQUIRE(gap > 0.2);

  // Budget (seed 7): 5000 episodes with α = 1e-2, then 100,000 with α = 2e-3
  // over which the weights are averaged (Polyak averaging cancels the noise
  // of a constant step). TD(0)'s expected update is w ← w + α(b − Aw), so it
  // forgets its start at the rate α·λ_min(A) per episode; here λ_min(A) ≈ 0.22
  // (the outer groups exchange little), so the first phase lasts
  // 5000 · 1e-2 · 0.22 ≈ 11 time constants. Gradient MC's matrix XᵀDX has
  // λ_min ≈ 6: it is much faster.
  const size_t d = walk.X.cols();
  SemiGradientTD0 td(d, 1e-2, gamma_);
  GradientMC mc(d, 1e-2, gamma_);
  rl::sdk::Rng rng(7);
  Eigen::VectorXd td_average = Eigen::VectorXd::Zero(d), mc_average = Eigen::VectorXd::Zero(d);
  const FeatureVector terminal_x;
  constexpr int warmup = 5000, averaged = 100000;
  for (int episode = 0; episode < warmup + averaged; ++episode) {
    if (episode == warmup) td.alpha = mc.alpha = 2e-3;
    for (const auto& t : RandomWalk::episode(rng)) {
      const FeatureVector x = walk.x(t.s);
      td.update(x, t.reward, t.terminal ? terminal_x : walk.x(t.s_next), t.terminal);
      mc.record(x, t.reward);
    }
    mc.end_episode();
    if (episode >= warmup) {
      td_average += to_eigen(td.weights()) / averaged;
      mc_average += to_eigen(mc.weights()) / averaged;
    }
  }
  const double td_to_td = rms_value_difference(walk.X, td_average, w_td);
  const double mc_to_mc = rms_value_difference(walk.X, mc_average, w_mc);
  INFO("TD(0) to w_TD " << td_to_td << ", gradient MC to w_MC " << mc_to_mc);
  REQUIRE(td_to_td < 0.01);
  REQUIRE(mc_to_mc < 0.01);
  // Each lands nearer its own solution than the other's.
  REQUIRE(td_to_td < rms_value_difference(walk.X, td_average, w_mc));
  REQUIRE(mc_to_mc < rms_value_difference(walk.X, mc_average, w_td));
}

TEST_CASE("LSTD refuses a negative or zero regulariser where it cannot work") {
  REQUIRE_THROWS(BatchLSTD(3, -1.0));
  REQUIRE_THROWS(IncrementalLSTD(3, 0.0));
  BatchLSTD singular(3, 0.0);
  REQUIRE_THROWS(singular.solve());
}
