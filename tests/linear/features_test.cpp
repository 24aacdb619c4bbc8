// Feature families: tile coding, polynomial, Fourier and RBF bases, the
// normaliser and per-action stacking, checked against values worked by hand.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <rl/features/box_normalizer.hpp>
#include <rl/features/fourier_basis.hpp>
#include <rl/features/linear_q.hpp>
#include <rl/features/polynomial_basis.hpp>
#include <rl/features/rbf_basis.hpp>
#include <rl/features/tile_coding.hpp>
#include <rl/sdk.hpp>
#include <set>

using namespace rl::features;
using Catch::Matchers::Contains;

namespace {

BoxNormalizer unit_box(size_t n) {
  return BoxNormalizer(std::vector<double>(n, 0.0), std::vector<double>(n, 1.0));
}

// Mountain Car's box.
BoxNormalizer mountain_car_box() { return BoxNormalizer({-1.2, -0.07}, {0.6, 0.07}); }

size_t shared(const FeatureVector& a, const FeatureVector& b) {
  const std::multiset<uint32_t> sa(a.index.begin(), a.index.end());
  size_t n = 0;
  for (uint32_t i : b.index) n += sa.count(i);
  return n;
}

}  // namespace

TEST_CASE("normaliser: maps the box to 0..1, clips outside, refuses unbounded boxes") {
  const BoxNormalizer n({-1.0, 0.0}, {1.0, 10.0});
  double u[2];
  const double s[] = {0.0, 2.5};
  n.normalize(s, u);
  REQUIRE(u[0] == Approx(0.5));
  REQUIRE(u[1] == Approx(0.25));
  const double outside[] = {-3.0, 11.0};
  n.normalize(outside, u);
  REQUIRE(u[0] == 0.0);
  REQUIRE(u[1] == 1.0);

  const double inf = std::numeric_limits<double>::infinity();
  const auto box = rl::sdk::Space::box({2}, {-1.0, -inf}, {1.0, inf});
  REQUIRE_THROWS_WITH(
      BoxNormalizer::from_space(box, {}, {}, "obs_low", "obs_high"),
      Contains("dimension 1 is unbounded") && Contains("obs_low") && Contains("obs_high"));
  // Explicit bounds make it usable.
  const auto ok = BoxNormalizer::from_space(box, {-1.0, -5.0}, {1.0, 5.0}, "obs_low", "obs_high");
  REQUIRE(ok.high()[1] == 5.0);
  REQUIRE_THROWS_WITH(BoxNormalizer::from_space(box, {-1.0}, {}, "obs_low", "obs_high"),
                      Contains("'obs_low' has 1 elements"));
}

TEST_CASE("tile coding: exactly `tilings` active features, one per tiling block, all in range") {
  const TileCoding tc(mountain_car_box(), 8, {8});
  REQUIRE(tc.dimension() == 8u * 9u * 9u);
  rl::sdk::Rng rng(5);
  FeatureVector x;
  for (int i = 0; i < 1000; ++i) {
    const double s[] = {rng.uniform(-1.2, 0.6), rng.uniform(-0.07, 0.07)};
    tc.compute(s, x);
    REQUIRE(x.size() == 8u);
    for (size_t t = 0; t < 8; ++t) {
      REQUIRE(x.value[t] == 1.0);
      REQUIRE(x.index[t] / 81u == t);  // tiling t's block of 9 × 9 tiles
    }
  }
  // The corners of the box are covered too.
  const double corner[] = {0.6, 0.07};
  tc.compute(corner, x);
  for (uint32_t i : x.index) REQUIRE(i < tc.dimension());
}

TEST_CASE("tile coding: the offsets of a 1-D, 4-tiling, 2-tile coding worked by hand") {
  // u ∈ [0,1], 2 tiles of width 1/2, 4 tilings; tiling t is shifted by
  // (t mod 4)/4 of a tile (displacement 1 in dimension 0), so it has 3 tiles
  // and its tile boundaries sit at u = (k − t/4)/2 for k = 1, 2.
  const TileCoding tc(unit_box(1), 4, {2});
  REQUIRE(tc.dimension() == 4u * 3u);
  FeatureVector x;
  // u = 0.45: tiling 0 → tile 0 (boundary at 0.5); tiling 1 → boundary at
  // 0.375 passed → tile 1; tilings 2, 3 → tile 1.
  const double s1[] = {0.45};
  tc.compute(s1, x);
  REQUIRE(x.index == std::vector<uint32_t>{0, 3 + 1, 6 + 1, 9 + 1});
  // u = 0.3: tiling 0 and 1 → tile 0; tiling 2 (boundary 0.25) → 1; tiling 3 (0.125) → 1.
  const double s2[] = {0.3};
  tc.compute(s2, x);
  REQUIRE(x.index == std::vector<uint32_t>{0, 3 + 0, 6 + 1, 9 + 1});
  // u = 1: every tiling's last covering tile: tiling 0 → 2 (u·2 = 2 exactly), others → 2.
  const double s3[] = {1.0};
  tc.compute(s3, x);
  REQUIRE(x.index == std::vector<uint32_t>{2, 3 + 2, 6 + 2, 9 + 2});
}

TEST_CASE("tile coding: asymmetric offsets in 2-D (dimension j displaced by (2j+1)·t)") {
  // 4 tilings, 1 tile per dimension → 2 × 2 tiles per tiling. Tiling 1 is
  // shifted by 1/4 of a tile in x and 3/4 in y: the point (0.8, 0.3) has
  // 0.8 + 0.25 ≥ 1 → column 1 and 0.3 + 0.75 ≥ 1 → row 1.
  const TileCoding tc(unit_box(2), 4, {1});
  FeatureVector x;
  const double s[] = {0.8, 0.3};
  tc.compute(s, x);
  REQUIRE(x.index[0] == 0u);                 // tiling 0: no shift
  REQUIRE(x.index[1] == 4u + 1u + 2u * 1u);  // tiling 1: column 1, row 1
  // Tiling 2: shifts 2/4 and 6/4 mod 1 = 2/4 → 0.8+0.5 → column 1; 0.3+0.5 → row 0.
  REQUIRE(x.index[2] == 8u + 1u);
  // Tiling 3: shifts 3/4 and 9/4 mod 1 = 1/4 → column 1; 0.3+0.25 → row 0.
  REQUIRE(x.index[3] == 12u + 1u);
}

TEST_CASE("tile coding generalises to nearby points and not to distant ones") {
  const TileCoding tc(mountain_car_box(), 8, {8});
  FeatureVector a, b, c, d;
  const double s[] = {-0.5, 0.0};
  const double near[] = {-0.5 + 0.02, 0.0};  // 0.02 = 0.09 of a tile width (0.225)
  const double mid[] = {-0.5 + 0.12, 0.0};   // about half a tile
  const double far[] = {0.3, 0.05};
  tc.compute(s, a);
  tc.compute(near, b);
  tc.compute(mid, c);
  tc.compute(far, d);
  REQUIRE(shared(a, a) == 8u);
  REQUIRE(shared(a, b) >= 6u);
  REQUIRE(shared(a, b) < 8u);  // not identical: 0.02 crosses some tiling's boundary
  REQUIRE(shared(a, c) < shared(a, b));
  REQUIRE(shared(a, c) >= 1u);
  REQUIRE(shared(a, d) == 0u);
}

TEST_CASE("tile coding: hashed indices stay below hash_size and repeat for the same tile") {
  const TileCoding tc(mountain_car_box(), 8, {8}, 512);
  REQUIRE(tc.dimension() == 512u);
  rl::sdk::Rng rng(9);
  FeatureVector x, y;
  std::set<uint32_t> seen;
  for (int i = 0; i < 2000; ++i) {
    const double s[] = {rng.uniform(-1.2, 0.6), rng.uniform(-0.07, 0.07)};
    tc.compute(s, x);
    REQUIRE(x.size() == 8u);
    for (uint32_t k : x.index) {
      REQUIRE(k < 512u);
      seen.insert(k);
    }
    tc.compute(s, y);
    REQUIRE(x.index == y.index);
  }
  // Up to 648 tiles hashed uniformly into 512 slots fill about
  // 512·(1 − e^(−648/512)) ≈ 367 of them; a poor hash would fill far fewer.
  REQUIRE(seen.size() > 300u);
  // Same tile in the unhashed coding ⇒ same hashed index.
  const TileCoding plain(mountain_car_box(), 8, {8});
  FeatureVector p1, p2, h1, h2;
  const double s1[] = {-0.50, 0.010}, s2[] = {-0.501, 0.0101};
  plain.compute(s1, p1);
  plain.compute(s2, p2);
  tc.compute(s1, h1);
  tc.compute(s2, h2);
  for (size_t t = 0; t < 8; ++t)
    if (p1.index[t] == p2.index[t]) REQUIRE(h1.index[t] == h2.index[t]);
}

TEST_CASE("tile coding: bad settings are refused with the parameter's name") {
  REQUIRE_THROWS_WITH(TileCoding(unit_box(2), 8, {8, 8, 8}), Contains("'tiles' has 3 numbers"));
  REQUIRE_THROWS_WITH(TileCoding(unit_box(2), 0, {8}), Contains("'tilings' is 0"));
  REQUIRE_THROWS_WITH(TileCoding(unit_box(8), 8, {100}), Contains("hash_size"));
}

TEST_CASE("polynomial basis: values worked by hand") {
  // Order 2 over two inputs: c ordered (0,0) (1,0) (2,0) (0,1) (1,1) (2,1) (0,2) (1,2) (2,2).
  const PolynomialBasis p(BoxNormalizer({0.0, -1.0}, {2.0, 1.0}), 2);
  REQUIRE(p.dimension() == 9u);
  FeatureVector x;
  const double s[] = {1.0, 0.0};  // u = (0.5, 0.5)
  p.compute(s, x);
  const double u1 = 0.5, u2 = 0.5;
  const std::vector<double> expected = {
      1, u1, u1 * u1, u2, u1 * u2, u1 * u1 * u2, u2 * u2, u1 * u2 * u2, u1 * u1 * u2 * u2};
  REQUIRE(x.size() == 9u);
  for (size_t i = 0; i < 9; ++i) REQUIRE(x.value[i] == Approx(expected[i]).margin(1e-15));
  const double s2[] = {2.0, -0.5};  // u = (1, 0.25)
  p.compute(s2, x);
  REQUIRE(x.value[4] == Approx(0.25));    // u1 u2
  REQUIRE(x.value[8] == Approx(0.0625));  // u1² u2²
  REQUIRE(x.value[6] == Approx(0.0625));  // u2²
}

TEST_CASE("Fourier basis: values worked by hand") {
  // Order 1 over two inputs: c = (0,0) (1,0) (0,1) (1,1); x_i = cos(π c·u).
  const FourierBasis f(unit_box(2), 1);
  REQUIRE(f.dimension() == 4u);
  FeatureVector x;
  const double s[] = {0.25, 0.5};
  f.compute(s, x);
  REQUIRE(x.value[0] == Approx(1.0));
  REQUIRE(x.value[1] == Approx(std::sqrt(0.5)));     // cos(π/4)
  REQUIRE(x.value[2] == Approx(0.0).margin(1e-15));  // cos(π/2)
  REQUIRE(x.value[3] == Approx(-std::sqrt(0.5)));    // cos(3π/4)
  // Order 3 in one dimension at u = 1/3: cos(0), cos(π/3), cos(2π/3), cos(π).
  const FourierBasis g(BoxNormalizer({0.0}, {3.0}), 3);
  const double t[] = {1.0};
  g.compute(t, x);
  REQUIRE(x.value[0] == Approx(1.0));
  REQUIRE(x.value[1] == Approx(0.5));
  REQUIRE(x.value[2] == Approx(-0.5));
  REQUIRE(x.value[3] == Approx(-1.0));
  REQUIRE(g.frequency_norm(3) == Approx(3.0));
  REQUIRE(f.frequency_norm(3) == Approx(std::sqrt(2.0)));
  // Konidaris et al.'s step factors 1/‖c‖, 1 for the constant feature.
  const auto rates = f.step_rates();
  REQUIRE(rates.size() == 4u);
  REQUIRE(rates[0] == 1.0);
  REQUIRE(rates[1] == Approx(1.0));
  REQUIRE(rates[2] == Approx(1.0));
  REQUIRE(rates[3] == Approx(1.0 / std::sqrt(2.0)));
  REQUIRE(g.step_rates()[2] == Approx(0.5));
}

TEST_CASE("RBF basis: values worked by hand") {
  // 3 centres per dimension at 0, 0.5, 1; σ = 0.5.
  const RbfBasis r(unit_box(2), 3, 0.5);
  REQUIRE(r.dimension() == 9u);
  REQUIRE(r.center(5) == std::vector<double>{1.0, 0.5});  // digits (2, 1)
  FeatureVector x;
  const double s[] = {0.5, 0.5};
  r.compute(s, x);
  REQUIRE(x.value[4] == Approx(1.0));                   // the centre itself
  REQUIRE(x.value[0] == Approx(std::exp(-0.5 / 0.5)));  // ‖(0.5,0.5)‖² = 0.5, 2σ² = 0.5
  REQUIRE(x.value[1] == Approx(std::exp(-0.25 / 0.5)));
  REQUIRE_THROWS_WITH(RbfBasis(unit_box(1), 3, 0.0), Contains("'rbf_width' is 0"));
}

TEST_CASE("linear q: per-action stacking keeps the actions' weights apart") {
  const TileCoding tc(unit_box(1), 2, {2});
  LinearQ q(tc.dimension(), 3, 0.0);
  FeatureVector x;
  const double s[] = {0.3};
  tc.compute(s, x);
  q.add(x, 1, 0.5);  // w_1 += 0.5 x
  REQUIRE(q.q(x, 0) == 0.0);
  REQUIRE(q.q(x, 1) == Approx(1.0));  // two active tiles × 0.5
  REQUIRE(q.q(x, 2) == 0.0);
  REQUIRE(q.max_q(x) == Approx(1.0));
  rl::sdk::Rng rng(1);
  REQUIRE(q.greedy(x, rng) == 1u);
  for (size_t k = tc.dimension(); k < 2 * tc.dimension(); ++k)
    REQUIRE((q.weights()[k] == 0.0 || q.weights()[k] == 0.5));
  // Per-feature rates scale each weight's step.
  LinearQ scaled(tc.dimension(), 2, 0.0);
  std::vector<double> rate(tc.dimension(), 1.0);
  rate[x.index[1]] = 0.25;
  scaled.set_feature_rates(rate);
  scaled.add(x, 1, 0.5);
  REQUIRE(scaled.weights()[tc.dimension() + x.index[0]] == 0.5);
  REQUIRE(scaled.weights()[tc.dimension() + x.index[1]] == 0.125);
  // Ties are broken at random: all three actions come up at a fresh state.
  LinearQ flat(tc.dimension(), 3, 0.0);
  std::set<size_t> chosen;
  for (int i = 0; i < 100; ++i) chosen.insert(flat.greedy(x, rng));
  REQUIRE(chosen.size() == 3u);
}
