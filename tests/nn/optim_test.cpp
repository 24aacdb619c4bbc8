// Adam against its published update, Polyak averaging, and checkpoints.
#include <catch2/catch.hpp>
#include <cmath>
#include <rl/nn/adam.hpp>
#include <rl/nn/mlp.hpp>
#include <rl/nn/target.hpp>
#include <string>

using rl::nn::Activation;
using rl::nn::Adam;
using rl::nn::Mlp;

namespace {

struct Buffer {
  std::string bytes;
  size_t read_at = 0;
  rl_ostream_t out() {
    return {&bytes, [](const rl_ostream_t* s, const void* p, uint64_t n) -> int64_t {
              static_cast<std::string*>(s->ctx)->append(static_cast<const char*>(p), n);
              return static_cast<int64_t>(n);
            }};
  }
  rl_istream_t in() {
    return {this, [](const rl_istream_t* s, void* p, uint64_t n) -> int64_t {
              auto* b = static_cast<Buffer*>(s->ctx);
              const uint64_t k = std::min<uint64_t>(n, b->bytes.size() - b->read_at);
              std::memcpy(p, b->bytes.data() + b->read_at, k);
              b->read_at += k;
              return static_cast<int64_t>(k);
            }};
  }
};

}  // namespace

TEST_CASE("Adam: the first steps follow Kingma & Ba's Algorithm 1") {
  Adam<double> adam(2, 0.1, 0.9, 0.999, 1e-8);
  Eigen::VectorXd theta(2), g(2);
  theta << 1.0, -1.0;
  // Written out: m = (1−β1) g, v = (1−β2) g², m̂ = g, v̂ = g² → step = α g/(|g| + ε).
  g << 0.5, -2.0;
  adam.step(theta, g);
  CHECK(theta(0) == Approx(1.0 - 0.1 * 0.5 / (0.5 + 1e-8)));
  CHECK(theta(1) == Approx(-1.0 + 0.1 * 2.0 / (2.0 + 1e-8)));
  // Second step by hand.
  Eigen::VectorXd g2(2);
  g2 << 1.0, 1.0;
  const Eigen::VectorXd before = theta;
  adam.step(theta, g2);
  for (int i = 0; i < 2; ++i) {
    const double m = 0.9 * (0.1 * g(i)) + 0.1 * g2(i);
    const double v = 0.999 * (0.001 * g(i) * g(i)) + 0.001 * g2(i) * g2(i);
    const double m_hat = m / (1 - 0.81), v_hat = v / (1 - 0.999 * 0.999);
    CHECK(theta(i) == Approx(before(i) - 0.1 * m_hat / (std::sqrt(v_hat) + 1e-8)));
  }
  CHECK(adam.steps() == 2);
}

TEST_CASE("Adam: minimises a quadratic") {
  Adam<double> adam(3, 0.05);
  Eigen::VectorXd theta = Eigen::VectorXd::Constant(3, 4.0), target(3);
  target << 1, -2, 0.5;
  for (int k = 0; k < 2000; ++k) adam.step(theta, 2 * (theta - target));
  CHECK((theta - target).norm() < 1e-3);
}

TEST_CASE("polyak_update: θ' ← τθ + (1−τ)θ'") {
  rl::sdk::Rng rng(1);
  Mlp<double> source({2, 3, 1}, Activation::relu, Activation::identity);
  Mlp<double> target = source;
  source.initialize(rng);
  target.initialize(rng);
  const Eigen::VectorXd before = target.parameters();
  rl::nn::polyak_update(target, source, 0.25);
  CHECK((target.parameters() - (0.25 * source.parameters() + 0.75 * before)).norm() < 1e-15);
  rl::nn::polyak_update(target, source, 1.0);
  CHECK(target.parameters() == source.parameters());
  Mlp<double> other({2, 4, 1}, Activation::relu, Activation::identity);
  CHECK_THROWS(rl::nn::polyak_update(other, source, 0.5));
}

TEST_CASE("Mlp and Adam: save and load round-trip, a network of other shape is refused") {
  rl::sdk::Rng rng(4);
  Mlp<float> net({3, 8, 2}, Activation::tanh, Activation::identity);
  net.initialize(rng);
  Adam<float> adam(net.parameter_count(), 1e-3f);
  Eigen::MatrixXf x = Eigen::MatrixXf::Random(3, 4);
  net.forward(x);
  net.backward(Eigen::MatrixXf::Ones(2, 4));
  adam.step(net.parameters(), net.gradients());

  Buffer buffer;
  const rl_ostream_t out = buffer.out();
  rl::sdk::ByteWriter writer(&out);
  net.save(writer);
  adam.save(writer);

  Mlp<float> copy({3, 8, 2}, Activation::tanh, Activation::identity);
  Adam<float> adam_copy(copy.parameter_count(), 1e-3f);
  const rl_istream_t in = buffer.in();
  rl::sdk::ByteReader reader(&in);
  copy.load(reader);
  adam_copy.load(reader);
  CHECK(copy.parameters() == net.parameters());
  CHECK(adam_copy.first_moment() == adam.first_moment());
  CHECK(adam_copy.second_moment() == adam.second_moment());
  CHECK(adam_copy.steps() == 1);
  // The same next step from both.
  adam.step(net.parameters(), net.gradients());
  adam_copy.step(copy.parameters(), net.gradients());
  CHECK(copy.parameters() == net.parameters());

  Buffer again;
  const rl_ostream_t out2 = again.out();
  rl::sdk::ByteWriter w2(&out2);
  net.save(w2);
  Mlp<float> wrong({3, 9, 2}, Activation::tanh, Activation::identity);
  const rl_istream_t in2 = again.in();
  rl::sdk::ByteReader r2(&in2);
  CHECK_THROWS_WITH(wrong.load(r2), Catch::Contains("other layer sizes"));
}
