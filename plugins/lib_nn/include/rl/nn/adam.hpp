// rl/nn/adam.hpp — the Adam optimiser (Kingma & Ba 2015, Algorithm 1).
#pragma once

#include <cstdint>
#include <rl/nn/types.hpp>
#include <rl/sdk/serialize.hpp>

namespace rl::nn {

template <class T>
class Adam {
 public:
  Adam() = default;
  // Moments for `parameter_count` parameters; alpha is the step size.
  explicit Adam(Index parameter_count, T alpha = T(1e-3), T beta1 = T(0.9), T beta2 = T(0.999),
                T epsilon = T(1e-8));

  // One descent step on θ with gradient g:
  //   m ← β1 m + (1−β1) g,  v ← β2 v + (1−β2) g²,
  //   θ ← θ − α m̂ / (√v̂ + ε)  with m̂ = m/(1−β1^t), v̂ = v/(1−β2^t).
  void step(VectorOut<T> theta, const VectorIn<T>& g);

  T alpha() const { return alpha_; }
  void set_alpha(T alpha) { alpha_ = alpha; }
  int64_t steps() const { return t_; }
  const Vector<T>& first_moment() const { return m_; }
  const Vector<T>& second_moment() const { return v_; }

  // m, v and t (the hyper-parameters come from the constructor).
  void save(sdk::ByteWriter& out) const;
  void load(sdk::ByteReader& in);

 private:
  T alpha_ = T(1e-3), beta1_ = T(0.9), beta2_ = T(0.999), epsilon_ = T(1e-8);
  double beta1_t_ = 1.0, beta2_t_ = 1.0;  // β^t, kept in double
  int64_t t_ = 0;
  Vector<T> m_, v_;
};

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace rl::nn
