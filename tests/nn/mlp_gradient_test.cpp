// Analytic gradients of Mlp against central finite differences (double).
#include <catch2/catch.hpp>
#include <rl/nn/mlp.hpp>

#include "../../plugins/lib_nn/src/kernels.hpp"
#include "finite_difference.hpp"

using rl::nn::Activation;
using rl::nn::Backward;
using rl::nn::Mlp;
using rl::nn::test::numerical_gradient;
using rl::nn::test::relative_error;

namespace {

// L = Σ_ij c_ij y_ij with fixed random c, so dL/dy = c.
struct Probe {
  Eigen::MatrixXd x, c;
  double loss(Mlp<double>& net) const { return (net.forward(x).array() * c.array()).sum(); }
};

Probe make_probe(const Mlp<double>& net, Eigen::Index n, rl::sdk::Rng& rng) {
  Probe p{Eigen::MatrixXd(net.inputs(), n), Eigen::MatrixXd(net.outputs(), n)};
  for (Eigen::Index k = 0; k < p.x.size(); ++k) p.x.data()[k] = rng.normal();
  for (Eigen::Index k = 0; k < p.c.size(); ++k) p.c.data()[k] = rng.normal();
  return p;
}

void check_network(Activation hidden, Activation output, uint64_t seed) {
  rl::sdk::Rng rng(seed);
  Mlp<double> net({3, 7, 5, 2}, hidden, output);
  net.initialize(rng);
  // Biases away from zero so ReLU kinks are not hit exactly by the probes.
  for (int l = 0; l < net.layers(); ++l)
    for (Eigen::Index i = 0; i < net.bias(l).size(); ++i) net.bias(l)(i) = rng.uniform(-0.5, 0.5);
  const Probe p = make_probe(net, 6, rng);

  net.forward(p.x);
  net.backward(p.c, Backward::both);
  const Eigen::MatrixXd analytic_theta = net.gradients();
  const Eigen::MatrixXd analytic_x = net.input_gradient();

  auto& theta = net.parameters();
  const Eigen::MatrixXd numeric_theta = numerical_gradient(theta, [&] { return p.loss(net); });
  CHECK(relative_error(analytic_theta, numeric_theta) < 1e-6);

  Eigen::MatrixXd x = p.x;
  const Eigen::MatrixXd numeric_x =
      numerical_gradient(x, [&] { return (net.forward(x).array() * p.c.array()).sum(); });
  CHECK(relative_error(analytic_x, numeric_x) < 1e-6);
}

}  // namespace

TEST_CASE("Mlp: parameter and input gradients match central differences") {
  SECTION("relu hidden, identity output") {
    check_network(Activation::relu, Activation::identity, 1);
  }
  SECTION("tanh hidden, tanh output") { check_network(Activation::tanh, Activation::tanh, 2); }
  SECTION("relu hidden, tanh output") { check_network(Activation::relu, Activation::tanh, 3); }
  SECTION("identity hidden, identity output") {
    check_network(Activation::identity, Activation::identity, 4);
  }
}

TEST_CASE("Mlp: forward computes W a + b layer by layer") {
  Mlp<double> net({2, 2, 1}, Activation::relu, Activation::identity);
  net.weight(0) << 1, -1, 2, 0.5;
  net.bias(0) << 0.5, -3;
  net.weight(1) << 2, 3;
  net.bias(1) << 0.25;
  Eigen::MatrixXd x(2, 2);
  x << 1, 0, 2, 4;  // columns (1, 2) and (0, 4)
  const Eigen::MatrixXd y = net.forward(x);
  // column 0: h = relu(1−2+0.5, 2+1−3) = (0, 0) → 0.25
  // column 1: h = relu(0−4+0.5, 0+2−3) = (0, 0) → 0.25
  CHECK(y(0, 0) == Approx(0.25));
  x << 3, 0, 1, -4;  // columns (3, 1) and (0, −4)
  const Eigen::MatrixXd z = net.forward(x);
  // column 0: h = relu(3−1+0.5, 6+0.5−3) = (2.5, 3.5) → 5 + 10.5 + 0.25
  // column 1: h = relu(0+4+0.5, 0−2−3) = (4.5, 0) → 9 + 0.25
  CHECK(z(0, 0) == Approx(15.75));
  CHECK(z(0, 1) == Approx(9.25));
}

TEST_CASE("Mlp: backward accumulates when asked and sums over the batch") {
  rl::sdk::Rng rng(5);
  Mlp<double> net({4, 6, 3}, Activation::tanh, Activation::identity);
  net.initialize(rng);
  const Probe p = make_probe(net, 5, rng);
  net.forward(p.x);
  net.backward(p.c);
  const Eigen::VectorXd once = net.gradients();
  net.backward(p.c, Backward::parameters, true);
  CHECK((net.gradients() - 2 * once).norm() < 1e-12 * once.norm());

  // The batch gradient equals the sum of the per-sample gradients.
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(net.parameter_count());
  for (Eigen::Index j = 0; j < p.x.cols(); ++j) {
    net.forward(p.x.col(j));
    net.backward(p.c.col(j));
    sum += net.gradients();
  }
  CHECK((sum - once).norm() < 1e-12 * once.norm());
}

TEST_CASE("Mlp: float and double agree, buffers are reused across batch sizes") {
  rl::sdk::Rng rng(9);
  Mlp<double> d({3, 16, 16, 2}, Activation::relu, Activation::tanh);
  d.initialize(rng);
  Mlp<float> f({3, 16, 16, 2}, Activation::relu, Activation::tanh);
  f.parameters() = d.parameters().cast<float>();
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(3, 10);
  const Eigen::MatrixXd yd = d.forward(x);
  const Eigen::MatrixXf yf = f.forward(x.cast<float>());
  CHECK((yd - yf.cast<double>()).cwiseAbs().maxCoeff() < 1e-5);
  // A batch of one after a batch of ten reuses the buffers. (Not bit-equal:
  // a one-column product takes another summation order than a ten-column one.)
  const Eigen::MatrixXd y1 = d.forward(x.col(3));
  CHECK((y1 - yd.col(3)).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("Mlp: rejects bad shapes with a message") {
  CHECK_THROWS_WITH((Mlp<double>({3}, Activation::relu, Activation::identity)),
                    Catch::Contains("at least"));
  CHECK_THROWS_WITH((Mlp<double>({3, 0, 1}, Activation::relu, Activation::identity)),
                    Catch::Contains("layer size 0"));
  Mlp<double> net({3, 4, 1}, Activation::relu, Activation::identity);
  CHECK_THROWS_WITH(net.forward(Eigen::MatrixXd::Zero(2, 1)), Catch::Contains("2 rows"));
}

#if RL_NN_DISPATCH
namespace {

void check_kernels_agree(const rl::nn::kernels::Table<double>& fast) {
  const auto& generic = rl::nn::kernels::generic::get<double>();
  rl::sdk::Rng rng(12);
  const Eigen::Index out = 37, in = 19, n = 23;
  Eigen::MatrixXd w(out, in), a(in, n), d(out, n);
  Eigen::VectorXd b(out);
  for (auto* m : {&w, &a, &d})
    for (Eigen::Index k = 0; k < m->size(); ++k) m->data()[k] = rng.normal();
  for (Eigen::Index k = 0; k < b.size(); ++k) b(k) = rng.normal();
  for (auto f : {Activation::identity, Activation::relu, Activation::tanh}) {
    Eigen::MatrixXd z1(out, n), z2(out, n);
    generic.forward(w.data(), b.data(), a.data(), z1.data(), out, in, n, f);
    fast.forward(w.data(), b.data(), a.data(), z2.data(), out, in, n, f);
    CHECK((z1 - z2).cwiseAbs().maxCoeff() < 1e-12);
    Eigen::MatrixXd d1 = d, d2 = d, gw1 = Eigen::MatrixXd::Zero(out, in), gw2 = gw1, x1(in, n),
                    x2(in, n);
    Eigen::VectorXd gb1 = Eigen::VectorXd::Zero(out), gb2 = gb1;
    generic.backward(w.data(), a.data(), z1.data(), d1.data(), gw1.data(), gb1.data(), x1.data(),
                     out, in, n, f);
    fast.backward(w.data(), a.data(), z1.data(), d2.data(), gw2.data(), gb2.data(), x2.data(), out,
                  in, n, f);
    CHECK((gw1 - gw2).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((gb1 - gb2).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((x1 - x2).cwiseAbs().maxCoeff() < 1e-12);
  }
  Eigen::VectorXd theta1 = Eigen::VectorXd::Zero(n + 3), theta2 = theta1, g(n + 3);
  Eigen::VectorXd m1 = theta1, m2 = theta1, v1 = theta1, v2 = theta1;
  for (int step = 0; step < 3; ++step) {
    for (Eigen::Index k = 0; k < g.size(); ++k) g(k) = rng.normal();
    generic.adam(theta1.data(), g.data(), m1.data(), v1.data(), g.size(), 0.9, 0.999, 0.01, 1.5,
                 1e-8);
    fast.adam(theta2.data(), g.data(), m2.data(), v2.data(), g.size(), 0.9, 0.999, 0.01, 1.5, 1e-8);
  }
  CHECK((theta1 - theta2).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((m1 - m2).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((v1 - v2).cwiseAbs().maxCoeff() < 1e-15);
}

}  // namespace

TEST_CASE("Mlp: the AVX2 and AVX-512 kernels agree with the baseline kernels") {
  INFO("kernels in use: " << rl::nn::kernel_isa());
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    check_kernels_agree(rl::nn::kernels::avx2::get<double>());
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl"))
    check_kernels_agree(rl::nn::kernels::avx512::get<double>());
}
#endif
