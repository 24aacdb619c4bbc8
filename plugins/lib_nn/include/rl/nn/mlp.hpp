// rl/nn/mlp.hpp — a dense multilayer perceptron with batched forward and
// backward passes.
//
//   Mlp<float> q({obs + act, 64, 64, 1}, Activation::relu, Activation::identity);
//   q.initialize(rng);
//   auto y = q.forward(x);          // x: inputs × n, y: outputs × n
//   q.backward(dL_dy);              // dL/dθ into q.gradients(), summed over the batch
//   adam.step(q.parameters(), q.gradients());
//
// Layer l computes a_{l+1} = f_l(W_l a_l + b_l). All parameters live in one
// flat vector (layer 0's W column-major, then b_0, then layer 1, ...) so that
// optimisers, Polyak averaging and checkpoints treat them as one θ. Buffers
// grow to the largest batch seen and are reused: after that, forward and
// backward allocate nothing. The views they return stay valid until the next
// forward on the same network.
#pragma once

#include <rl/nn/activation.hpp>
#include <rl/nn/init.hpp>
#include <rl/nn/types.hpp>
#include <rl/sdk/random.hpp>
#include <rl/sdk/serialize.hpp>
#include <vector>

namespace rl::nn {

// {inputs, hidden..., outputs}: the `sizes` of an Mlp with these hidden layer widths.
inline std::vector<int> layer_sizes(int inputs, const std::vector<int>& hidden, int outputs) {
  std::vector<int> sizes{inputs};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(outputs);
  return sizes;
}

template <class T>
class Mlp {
 public:
  using Scalar = T;

  Mlp() = default;
  // sizes = {inputs, hidden..., outputs} (at least two entries, all ≥ 1);
  // `hidden` after every layer but the last, `output` after the last.
  // Parameters start at zero: call initialize().
  Mlp(std::vector<int> sizes, Activation hidden, Activation output);

  void initialize(sdk::Rng& rng, Init rule = Init::automatic);

  int inputs() const { return sizes_.front(); }
  int outputs() const { return sizes_.back(); }
  int layers() const { return static_cast<int>(sizes_.size()) - 1; }
  const std::vector<int>& sizes() const { return sizes_; }
  Activation hidden_activation() const { return hidden_; }
  Activation output_activation() const { return output_; }

  // θ and dL/dθ as flat vectors (same layout).
  Vector<T>& parameters() { return theta_; }
  const Vector<T>& parameters() const { return theta_; }
  Vector<T>& gradients() { return grad_; }
  const Vector<T>& gradients() const { return grad_; }
  Index parameter_count() const { return theta_.size(); }

  // Views of layer l's W (out × in) and b (out) inside θ, and of their gradients.
  Eigen::Map<Matrix<T>> weight(int l);
  Eigen::Map<const Matrix<T>> weight(int l) const;
  Eigen::Map<Vector<T>> bias(int l);
  Eigen::Map<const Vector<T>> bias(int l) const;
  Eigen::Map<Matrix<T>> weight_gradient(int l);
  Eigen::Map<Vector<T>> bias_gradient(int l);

  // Forward pass on a batch x (inputs × n); returns the outputs (outputs × n)
  // and keeps the activations for backward.
  Eigen::Ref<const Matrix<T>> forward(const MatrixIn<T>& x);

  // Backward pass for the last forward. dy = dL/dy (outputs × n). Writes
  // dL/dθ = Σ over the batch into gradients() (overwriting; accumulate = true
  // adds to it) and/or dL/dx into input_gradient().
  void backward(const MatrixIn<T>& dy, Backward what = Backward::parameters,
                bool accumulate = false);
  // dL/dx of the last backward that asked for it (inputs × n).
  Eigen::Ref<const Matrix<T>> input_gradient() const;

  // The outputs of the last forward (outputs × n).
  Eigen::Ref<const Matrix<T>> output() const;

  // θ only (the shape is fixed by the constructor); load checks the sizes.
  void save(sdk::ByteWriter& out) const;
  void load(sdk::ByteReader& in);

 private:
  void reserve(Index batch);
  Activation activation_of(int l) const { return l + 1 == layers() ? output_ : hidden_; }

  std::vector<int> sizes_;
  Activation hidden_ = Activation::relu;
  Activation output_ = Activation::identity;
  std::vector<Index> offsets_;  // start of W_l in θ; b_l follows it
  Vector<T> theta_, grad_;
  Index capacity_ = 0, batch_ = 0;
  std::vector<Matrix<T>> a_;      // a_0 = x, a_l = outputs of layer l-1 (rows × capacity)
  std::vector<Matrix<T>> delta_;  // dL/dz_l, then dL/da_l when propagating
  Matrix<T> dx_;
};

// The instruction set the dense-layer kernels run with on this machine:
// "generic" (the compiler's baseline), "avx2+fma" or "avx512", chosen at run
// time by CPUID, or forced by the environment variable RL_NN_KERNELS =
// "generic" | "avx2" | "avx512" (an unsupported choice throws invalid_argument).
const char* kernel_isa();

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace rl::nn
