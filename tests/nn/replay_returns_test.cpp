// Replay buffer (ring, uniform sampling, checkpoints) and returns/GAE.
#include <catch2/catch.hpp>
#include <cstring>
#include <rl/nn/replay_buffer.hpp>
#include <rl/nn/returns.hpp>
#include <string>
#include <vector>

using rl::nn::ReplayBuffer;

namespace {

std::string saved(const ReplayBuffer<double>& buffer) {
  std::string bytes;
  const rl_ostream_t out{&bytes, [](const rl_ostream_t* s, const void* p, uint64_t n) -> int64_t {
                           static_cast<std::string*>(s->ctx)->append(static_cast<const char*>(p),
                                                                     n);
                           return static_cast<int64_t>(n);
                         }};
  rl::sdk::ByteWriter w(&out);
  buffer.save(w);
  return bytes;
}

struct Reader {
  std::string bytes;
  size_t at = 0;
};

void load(ReplayBuffer<double>& buffer, Reader& r) {
  const rl_istream_t in{&r, [](const rl_istream_t* s, void* p, uint64_t n) -> int64_t {
                          auto* rd = static_cast<Reader*>(s->ctx);
                          const uint64_t k = std::min<uint64_t>(n, rd->bytes.size() - rd->at);
                          std::memcpy(p, rd->bytes.data() + rd->at, k);
                          rd->at += k;
                          return static_cast<int64_t>(k);
                        }};
  rl::sdk::ByteReader reader(&in);
  buffer.load(reader);
}

// Transition k: s = (k, −k), a = 10k, r = 100k, s' = (k+1, −k−1), terminal when k % 4 == 3.
void add(ReplayBuffer<double>& b, int k) {
  const double s[] = {double(k), -double(k)}, a[] = {10.0 * k}, s2[] = {k + 1.0, -(k + 1.0)};
  b.add(s, a, 100.0 * k, s2, k % 4 == 3);
}

}  // namespace

TEST_CASE("ReplayBuffer: keeps the last `capacity` transitions, sampled whole and uniformly") {
  ReplayBuffer<double> b(2, 1, 5);
  for (int k = 0; k < 8; ++k) add(b, k);  // 0, 1, 2 overwritten by 5, 6, 7
  CHECK(b.size() == 5);
  rl::sdk::Rng rng(2);
  ReplayBuffer<double>::Batch batch;
  std::vector<int> seen(8, 0);
  for (int rep = 0; rep < 2000; ++rep) {
    b.sample(10, rng, batch);
    for (int j = 0; j < 10; ++j) {
      const int k = static_cast<int>(batch.observations(0, j));
      REQUIRE(k >= 3);
      REQUIRE(batch.observations(1, j) == -k);
      REQUIRE(batch.actions(0, j) == 10.0 * k);
      REQUIRE(batch.rewards(j) == 100.0 * k);
      REQUIRE(batch.next_observations(0, j) == k + 1);
      REQUIRE(batch.terminated(j) == (k % 4 == 3 ? 1.0 : 0.0));
      seen[k]++;
    }
  }
  // 20000 draws over 5 slots: 4000 each, σ ≈ 57.
  for (int k = 3; k < 8; ++k) CHECK(std::abs(seen[k] - 4000) < 300);
}

TEST_CASE("ReplayBuffer: a loaded buffer samples exactly as the original") {
  ReplayBuffer<double> b(2, 1, 6);
  for (int k = 0; k < 9; ++k) add(b, k);
  Reader r{saved(b)};
  ReplayBuffer<double> c(2, 1, 6);
  load(c, r);
  add(b, 9);
  add(c, 9);
  rl::sdk::Rng r1(5), r2(5);
  ReplayBuffer<double>::Batch x, y;
  b.sample(32, r1, x);
  c.sample(32, r2, y);
  CHECK(x.observations == y.observations);
  CHECK(x.actions == y.actions);
  CHECK(x.rewards == y.rewards);
  CHECK(x.terminated == y.terminated);

  ReplayBuffer<double> other(2, 1, 7);
  Reader again{saved(b)};
  CHECK_THROWS_WITH(load(other, again), Catch::Contains("capacity"));
}

TEST_CASE("discounted_returns: G_t = R_{t+1} + γ G_{t+1}") {
  const std::vector<double> r = {1, 0, 2};
  std::vector<double> g(3);
  rl::nn::discounted_returns(r, 0.5, 0.0, g);
  CHECK(g[2] == 2.0);
  CHECK(g[1] == 0 + 0.5 * 2);
  CHECK(g[0] == 1 + 0.5 * 1);
  rl::nn::discounted_returns(r, 0.5, 8.0, g);  // bootstrapped from V(s_T) = 8
  CHECK(g[2] == 2 + 0.5 * 8);
}

TEST_CASE("gae: λ = 0 is the TD error, λ = 1 is G_t − V(s_t)") {
  const std::vector<double> r = {1, -1, 2, 0.5};
  const std::vector<double> v = {0.3, 0.1, -0.4, 0.2};
  const double last = 0.7, gamma = 0.9;
  std::vector<double> a(4), g(4);
  rl::nn::gae(r, v, last, gamma, 0.0, a);
  for (size_t t = 0; t < 4; ++t) {
    const double v_next = t + 1 < 4 ? v[t + 1] : last;
    CHECK(a[t] == Approx(r[t] + gamma * v_next - v[t]));
  }
  rl::nn::gae(r, v, last, gamma, 1.0, a);
  rl::nn::discounted_returns(r, gamma, last, g);
  for (size_t t = 0; t < 4; ++t) CHECK(a[t] == Approx(g[t] - v[t]));
  // λ = 0.5 by hand for the last two steps.
  rl::nn::gae(r, v, last, gamma, 0.5, a);
  const double d3 = r[3] + gamma * last - v[3], d2 = r[2] + gamma * v[3] - v[2];
  CHECK(a[3] == Approx(d3));
  CHECK(a[2] == Approx(d2 + gamma * 0.5 * d3));
}
