#include <catch2/catch.hpp>
#include <rl/sdk.hpp>

using rl::sdk::Rng;
using rl::sdk::Space;

TEST_CASE("Rng: same seed, same draws, different seed, different draws") {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    REQUIRE(x == b.next_u64());
    (void)c;
  }
  Rng d(42), e(43);
  REQUIRE(d.next_u64() != e.next_u64());
}

TEST_CASE("Rng: uniform in 0 <= u < 1, below(n) in range and roughly uniform, normal moments") {
  Rng r(7);
  int counts[5] = {0, 0, 0, 0, 0};
  double sum = 0, sum2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    const auto k = r.below(5);
    REQUIRE(k < 5);
    counts[k]++;
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
  }
  for (int k : counts) REQUIRE(std::abs(k - n / 5) < 1000);
  REQUIRE(std::abs(sum / n) < 0.02);
  REQUIRE(std::abs(sum2 / n - 1.0) < 0.02);
}

TEST_CASE("Rng: state round-trips, including the spare normal") {
  Rng r(3);
  (void)r.normal();
  const auto st = r.state();
  const double next = r.normal();
  Rng q(0);
  q.set_state(st);
  REQUIRE(q.normal() == next);
}

TEST_CASE("Space: contains") {
  const Space d = Space::discrete(4);
  const double ok[] = {3.0}, frac[] = {1.5}, neg[] = {-1.0}, big[] = {4.0};
  REQUIRE(d.contains(ok));
  REQUIRE_FALSE(d.contains(frac));
  REQUIRE_FALSE(d.contains(neg));
  REQUIRE_FALSE(d.contains(big));
  const Space b = Space::box(2, -1.0, 1.0);
  const double in[] = {0.5, -1.0}, out[] = {0.5, 1.5}, nan[] = {0.0, std::nan("")};
  REQUIRE(b.contains(in));
  REQUIRE_FALSE(b.contains(out));
  REQUIRE_FALSE(b.contains(nan));
  REQUIRE(b.to_c().size == 2);
  REQUIRE(Space::from_c(b.to_c()).high() == b.high());
}
