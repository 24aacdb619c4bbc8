#include <rl/nn/mlp.hpp>
#include <rl/nn/serialize.hpp>
#include <rl/sdk/error.hpp>
#include <string>

#include "kernels.hpp"

namespace rl::nn {

template <class T>
Mlp<T>::Mlp(std::vector<int> sizes, Activation hidden, Activation output)
    : sizes_(std::move(sizes)), hidden_(hidden), output_(output) {
  kernels::table<T>();  // choose the kernels now: a bad RL_NN_KERNELS fails at construction
  if (sizes_.size() < 2)
    throw sdk::invalid_argument("Mlp: needs at least an input and an output size");
  for (int s : sizes_)
    if (s < 1)
      throw sdk::invalid_argument("Mlp: layer size " + std::to_string(s) + " (sizes must be >= 1)");
  Index offset = 0;
  for (int l = 0; l < layers(); ++l) {
    offsets_.push_back(offset);
    offset += Index(sizes_[l + 1]) * sizes_[l] + sizes_[l + 1];
  }
  theta_ = Vector<T>::Zero(offset);
  grad_ = Vector<T>::Zero(offset);
  a_.resize(sizes_.size());
  delta_.resize(sizes_.size());
}

template <class T>
void Mlp<T>::initialize(sdk::Rng& rng, Init rule) {
  for (int l = 0; l < layers(); ++l)
    initialize_layer<T>(weight(l), bias(l), rule, activation_of(l) == Activation::relu, rng);
}

template <class T>
Eigen::Map<Matrix<T>> Mlp<T>::weight(int l) {
  return {theta_.data() + offsets_[l], sizes_[l + 1], sizes_[l]};
}
template <class T>
Eigen::Map<const Matrix<T>> Mlp<T>::weight(int l) const {
  return {theta_.data() + offsets_[l], sizes_[l + 1], sizes_[l]};
}
template <class T>
Eigen::Map<Vector<T>> Mlp<T>::bias(int l) {
  return {theta_.data() + offsets_[l] + Index(sizes_[l + 1]) * sizes_[l], sizes_[l + 1]};
}
template <class T>
Eigen::Map<const Vector<T>> Mlp<T>::bias(int l) const {
  return {theta_.data() + offsets_[l] + Index(sizes_[l + 1]) * sizes_[l], sizes_[l + 1]};
}
template <class T>
Eigen::Map<Matrix<T>> Mlp<T>::weight_gradient(int l) {
  return {grad_.data() + offsets_[l], sizes_[l + 1], sizes_[l]};
}
template <class T>
Eigen::Map<Vector<T>> Mlp<T>::bias_gradient(int l) {
  return {grad_.data() + offsets_[l] + Index(sizes_[l + 1]) * sizes_[l], sizes_[l + 1]};
}

template <class T>
void Mlp<T>::reserve(Index batch) {
  if (batch <= capacity_) return;
  for (size_t k = 0; k < sizes_.size(); ++k) {
    a_[k].resize(sizes_[k], batch);
    delta_[k].resize(sizes_[k], batch);
  }
  dx_.resize(sizes_.front(), batch);
  capacity_ = batch;
}

template <class T>
Eigen::Ref<const Matrix<T>> Mlp<T>::forward(const MatrixIn<T>& x) {
  if (x.rows() != inputs())
    throw sdk::invalid_argument("Mlp::forward: input has " + std::to_string(x.rows()) +
                                " rows; the network takes " + std::to_string(inputs()));
  const Index n = x.cols();
  reserve(n);
  batch_ = n;
  a_[0].leftCols(n) = x;
  const auto& k = kernels::table<T>();
  for (int l = 0; l < layers(); ++l)  // a_{l+1} = f_l(W_l a_l + b_l)
    k.forward(theta_.data() + offsets_[l], bias(l).data(), a_[l].data(), a_[l + 1].data(),
              sizes_[l + 1], sizes_[l], n, activation_of(l));
  return a_.back().leftCols(n);
}

template <class T>
Eigen::Ref<const Matrix<T>> Mlp<T>::output() const {
  return a_.back().leftCols(batch_);
}

template <class T>
void Mlp<T>::backward(const MatrixIn<T>& dy, Backward what, bool accumulate) {
  const Index n = batch_;
  if (dy.rows() != outputs() || dy.cols() != n)
    throw sdk::invalid_argument("Mlp::backward: dL/dy is " + std::to_string(dy.rows()) + "×" +
                                std::to_string(dy.cols()) + "; the last forward gave " +
                                std::to_string(outputs()) + "×" + std::to_string(n));
  const bool want_params = what != Backward::inputs;
  const bool want_inputs = what != Backward::parameters;
  if (want_params && !accumulate) grad_.setZero();
  delta_.back().leftCols(n) = dy;
  const auto& k = kernels::table<T>();
  for (int l = layers() - 1; l >= 0; --l) {
    // δ_l = dL/da_{l+1} ⊙ f_l'; ∂L/∂W_l = δ_l a_lᵀ; ∂L/∂b_l = Σ δ_l; dL/da_l = W_lᵀ δ_l.
    T* d_in = l > 0 ? delta_[l].data() : (want_inputs ? dx_.data() : nullptr);
    k.backward(theta_.data() + offsets_[l], a_[l].data(), a_[l + 1].data(), delta_[l + 1].data(),
               want_params ? weight_gradient(l).data() : nullptr, bias_gradient(l).data(), d_in,
               sizes_[l + 1], sizes_[l], n, activation_of(l));
  }
}

template <class T>
Eigen::Ref<const Matrix<T>> Mlp<T>::input_gradient() const {
  return dx_.leftCols(batch_);
}

template <class T>
void Mlp<T>::save(sdk::ByteWriter& out) const {
  out.pod<uint64_t>(sizes_.size());
  for (int s : sizes_) out.pod<int64_t>(s);
  save_matrix(out, theta_);
}

template <class T>
void Mlp<T>::load(sdk::ByteReader& in) {
  const auto count = in.pod<uint64_t>();
  bool same = count == sizes_.size();
  for (uint64_t k = 0; k < count && k < 64; ++k) {
    const auto s = in.pod<int64_t>();
    if (k < sizes_.size() && s != sizes_[k]) same = false;
  }
  if (!same || count >= 64)
    throw sdk::invalid_argument("checkpoint: a network was saved with other layer sizes");
  load_matrix(in, theta_, "network parameters");
}

const char* kernel_isa() { return kernels::table<float>().name; }

template class Mlp<float>;
template class Mlp<double>;

}  // namespace rl::nn
