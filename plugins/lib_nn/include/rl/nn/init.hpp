// rl/nn/init.hpp — weight initialisation from rl::sdk::Rng.
#pragma once

#include <cmath>
#include <rl/nn/types.hpp>
#include <rl/sdk/random.hpp>

namespace rl::nn {

enum class Init {
  automatic,       // He for layers followed by ReLU, Xavier otherwise; biases 0
  xavier_uniform,  // W ~ U(±√(6/(fan_in + fan_out))), Glorot & Bengio 2010 eq. 16; biases 0
  he_uniform,      // W ~ U(±√(6/fan_in)), He et al. 2015 (variance 2/fan_in); biases 0
  he_normal,       // W ~ N(0, 2/fan_in), He et al. 2015 eq. 10; biases 0
  fan_in_uniform   // W, b ~ U(±1/√fan_in): PyTorch's nn.Linear default (used by the TD3 paper's
                   // code)
};

// Fills W (out × in) and b (out) by the rule; `relu_follows` selects He for Init::automatic.
template <class T>
void initialize_layer(MatrixOut<T> w, VectorOut<T> b, Init rule, bool relu_follows, sdk::Rng& rng) {
  const double fan_in = static_cast<double>(w.cols());
  const double fan_out = static_cast<double>(w.rows());
  if (rule == Init::automatic) rule = relu_follows ? Init::he_uniform : Init::xavier_uniform;
  auto fill_uniform = [&rng](auto&& m, double bound) {
    for (Index j = 0; j < m.cols(); ++j)
      for (Index i = 0; i < m.rows(); ++i) m(i, j) = static_cast<T>(rng.uniform(-bound, bound));
  };
  b.setZero();
  switch (rule) {
    case Init::xavier_uniform:
      fill_uniform(w, std::sqrt(6.0 / (fan_in + fan_out)));
      break;
    case Init::he_uniform:
      fill_uniform(w, std::sqrt(6.0 / fan_in));
      break;
    case Init::he_normal:
      for (Index j = 0; j < w.cols(); ++j)
        for (Index i = 0; i < w.rows(); ++i)
          w(i, j) = static_cast<T>(rng.normal(0.0, std::sqrt(2.0 / fan_in)));
      break;
    case Init::fan_in_uniform:
      fill_uniform(w, 1.0 / std::sqrt(fan_in));
      fill_uniform(b, 1.0 / std::sqrt(fan_in));
      break;
    case Init::automatic:
      break;
  }
}

}  // namespace rl::nn
