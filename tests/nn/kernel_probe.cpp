// Prints the kernel build in use and the hash of a fixed training run (seed 1),
// e.g. "avx512 5f3c...". tests/nn runs it under qemu-x86_64 with CPUs that lack
// AVX-512 or AVX altogether (any AVX instruction there is SIGILL) and natively
// with RL_NN_KERNELS naming the same build: the hashes must be equal.
#include <cinttypes>
#include <cstdio>
#include <exception>

#include "kernel_workload.hpp"

int main() {
  try {
    const auto r = rl::nn::test::kernel_workload(1, 0, 10);
    std::printf("%s %016" PRIx64 "\n", rl::nn::kernel_isa(), r.hash);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kernel_probe: %s\n", e.what());
    return 1;
  }
}
