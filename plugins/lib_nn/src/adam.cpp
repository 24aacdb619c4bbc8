#include <cmath>
#include <rl/nn/adam.hpp>
#include <rl/nn/serialize.hpp>

#include "kernels.hpp"

namespace rl::nn {

template <class T>
Adam<T>::Adam(Index parameter_count, T alpha, T beta1, T beta2, T epsilon)
    : alpha_(alpha),
      beta1_(beta1),
      beta2_(beta2),
      epsilon_(epsilon),
      m_(Vector<T>::Zero(parameter_count)),
      v_(Vector<T>::Zero(parameter_count)) {}

template <class T>
void Adam<T>::step(VectorOut<T> theta, const VectorIn<T>& g) {
  if (theta.size() != m_.size() || g.size() != m_.size())
    throw sdk::invalid_argument("Adam::step: " + std::to_string(theta.size()) + " parameters and " +
                                std::to_string(g.size()) + " gradients for an optimiser of " +
                                std::to_string(m_.size()));
  ++t_;
  beta1_t_ *= static_cast<double>(beta1_);
  beta2_t_ *= static_cast<double>(beta2_);
  const T step = static_cast<T>(static_cast<double>(alpha_) / (1.0 - beta1_t_));  // α / (1 − β1^t)
  const T sqrt_c2 = static_cast<T>(1.0 / std::sqrt(1.0 - beta2_t_));  // √v̂ = √v / √(1 − β2^t)
  kernels::table<T>().adam(theta.data(), g.data(), m_.data(), v_.data(), m_.size(), beta1_, beta2_,
                           step, sqrt_c2, epsilon_);
}

template <class T>
void Adam<T>::save(sdk::ByteWriter& out) const {
  out.pod<int64_t>(t_);
  out.pod<double>(beta1_t_);
  out.pod<double>(beta2_t_);
  save_matrix(out, m_);
  save_matrix(out, v_);
}

template <class T>
void Adam<T>::load(sdk::ByteReader& in) {
  t_ = in.pod<int64_t>();
  beta1_t_ = in.pod<double>();
  beta2_t_ = in.pod<double>();
  load_matrix(in, m_, "Adam first moment");
  load_matrix(in, v_, "Adam second moment");
}

template class Adam<float>;
template class Adam<double>;

}  // namespace rl::nn
