// Run-time choice of the kernel build. This file is compiled for the baseline
// instruction set, like everything but kernels_avx2.cpp and kernels_avx512.cpp;
// those hold no static initialisers and share no symbols with the rest (checked
// by tests/nn/check_kernel_objects.cmake), so no AVX instruction runs before
// the CPUID test below has picked their table.
#include "kernels.hpp"

#include <cstdlib>
#include <rl/sdk/error.hpp>
#include <string>

namespace rl::nn::kernels {

namespace {

#if RL_NN_DISPATCH
bool cpu_has_avx2_fma() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

bool cpu_has_avx512() {
  __builtin_cpu_init();
  return cpu_has_avx2_fma() && __builtin_cpu_supports("avx512f") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512vl");
}
#endif

// The best build the CPU runs, or the one RL_NN_KERNELS names ("generic",
// "avx2" or "avx512"; unset, empty or "auto": the best). The two builds round
// differently, so RL_NN_KERNELS=generic gives the same numbers on every x86-64.
template <class T>
const Table<T>& choose() {
  const char* env = std::getenv("RL_NN_KERNELS");
  const std::string want = env != nullptr ? env : "";
#if RL_NN_DISPATCH
  if (want.empty() || want == "auto")
    return cpu_has_avx512()     ? avx512::get<T>()
           : cpu_has_avx2_fma() ? avx2::get<T>()
                                : generic::get<T>();
  if (want == "avx512" && cpu_has_avx512()) return avx512::get<T>();
  if (want == "avx2" && cpu_has_avx2_fma()) return avx2::get<T>();
#else
  if (want.empty() || want == "auto") return generic::get<T>();
#endif
  if (want == "generic") return generic::get<T>();
  throw sdk::invalid_argument("RL_NN_KERNELS = '" + want +
                              "': this build and CPU run 'auto', 'generic'" +
                              (RL_NN_DISPATCH ? std::string(" and what the CPU supports of "
                                                            "'avx2' (AVX2 + FMA) and 'avx512'")
                                              : std::string()));
}

}  // namespace

template <class T>
const Table<T>& table() {
  static const Table<T>& chosen = choose<T>();
  return chosen;
}

template const Table<float>& table<float>();
template const Table<double>& table<double>();

}  // namespace rl::nn::kernels
