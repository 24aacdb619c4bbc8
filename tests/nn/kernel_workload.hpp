// A small training run through every dense-layer kernel (forward, backward with
// parameter and input gradients, relu/tanh/identity, Adam), as TD3's actor and
// critic use them, for the determinism and dispatch tests: the result is a hash
// of the final parameters' bits.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <rl/nn/adam.hpp>
#include <rl/nn/mlp.hpp>
#include <vector>

namespace rl::nn::test {

struct WorkloadResult {
  uint64_t hash = 0;        // FNV-1a over the actor's and the critic's θ
  uintptr_t alignment = 0;  // address of the critic's θ modulo 64
};

// `pad_bytes` of heap are taken first, so that the networks' buffers land at
// other addresses (and other offsets from a 32- or 64-byte boundary).
inline WorkloadResult kernel_workload(uint64_t seed, std::size_t pad_bytes, int steps = 200) {
  std::vector<char> pad(pad_bytes);
  sdk::Rng rng(seed);
  const Index n = 100;
  Mlp<float> actor({3, 64, 64, 1}, Activation::relu, Activation::tanh);
  Mlp<float> critic({4, 64, 64, 1}, Activation::relu, Activation::identity);
  actor.initialize(rng, Init::fan_in_uniform);
  critic.initialize(rng, Init::fan_in_uniform);
  Adam<float> actor_adam(actor.parameter_count()), critic_adam(critic.parameter_count());
  Matrix<float> s(3, n), sa(4, n), y(1, n), dq(1, n), da(1, n);
  for (int k = 0; k < steps; ++k) {
    for (Index j = 0; j < n; ++j) {
      for (Index i = 0; i < 3; ++i) s(i, j) = static_cast<float>(rng.normal());
      sa(3, j) = static_cast<float>(rng.uniform(-1.0, 1.0));
      y(0, j) = static_cast<float>(std::sin(s(0, j)) - s(1, j) * sa(3, j));
    }
    sa.topRows(3) = s;
    // Critic: least squares on y; actor: ascend Q(s, π(s)) through ∇_a Q.
    dq = (critic.forward(sa) - y) * (2.0f / static_cast<float>(n));
    critic.backward(dq, Backward::both);
    critic_adam.step(critic.parameters(), critic.gradients());
    sa.bottomRows(1) = actor.forward(s);
    critic.forward(sa);
    dq.setConstant(-1.0f / static_cast<float>(n));
    critic.backward(dq, Backward::inputs);
    da = critic.input_gradient().bottomRows(1);
    actor.backward(da);
    actor_adam.step(actor.parameters(), actor.gradients());
  }
  WorkloadResult out;
  out.hash = 1469598103934665603ULL;
  for (const auto* net : {&actor, &critic}) {
    const auto& theta = net->parameters();
    const auto* bytes = reinterpret_cast<const unsigned char*>(theta.data());
    for (std::size_t i = 0; i < static_cast<std::size_t>(theta.size()) * sizeof(float); ++i)
      out.hash = (out.hash ^ bytes[i]) * 1099511628211ULL;
  }
  out.alignment = reinterpret_cast<uintptr_t>(critic.parameters().data()) % 64;
  return out;
}

}  // namespace rl::nn::test
