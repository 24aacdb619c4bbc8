// The dense-layer kernels behind Mlp, on raw column-major arrays (leading
// dimension = rows). Built for the compiler's baseline instruction set and,
// when RL_NN_DISPATCH is on, for AVX2 + FMA and for AVX-512, each with a
// privately renamed Eigen; table() picks the best the CPU has, once.
// Internal to rl::nn.
#pragma once

#include <cstddef>
#include <rl/nn/activation.hpp>

namespace rl::nn::kernels {

using Size = std::ptrdiff_t;

template <class T>
struct Table {
  const char* name;
  // z (out × n) = f(W a + b) for W (out × in), a (in × n), b (out).
  void (*forward)(const T* w, const T* b, const T* a, T* z, Size out, Size in, Size n,
                  Activation f);
  // On entry d (out × n) = dL/da_out; on exit dL/dz = d ⊙ f'(z), computed from
  // a_out = f(z). Then gw (out × in) += d aᵀ and gb += Σ_columns d when gw is
  // non-null, and d_in (in × n) = Wᵀ d when d_in is non-null.
  void (*backward)(const T* w, const T* a_in, const T* a_out, T* d, T* gw, T* gb, T* d_in, Size out,
                   Size in, Size n, Activation f);
  // One Adam step on n parameters (Kingma & Ba 2015, Algorithm 1):
  // m ← β1 m + (1−β1) g, v ← β2 v + (1−β2) g², θ ← θ − step · m / (√v · sqrt_c2 + ε)
  // with step = α / (1 − β1^t) and sqrt_c2 = 1 / √(1 − β2^t).
  void (*adam)(T* theta, const T* g, T* m, T* v, Size n, T beta1, T beta2, T step, T sqrt_c2,
               T epsilon);
};

template <class T>
const Table<T>& table();

// Defined by each build of kernels_impl.inc.
namespace generic {
template <class T>
const Table<T>& get();
}
namespace avx2 {
template <class T>
const Table<T>& get();
}
namespace avx512 {
template <class T>
const Table<T>& get();
}

}  // namespace rl::nn::kernels
