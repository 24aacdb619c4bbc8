// A deterministic policy a = μ(s, θ) into a bounded box: an MLP with a tanh
// output y ∈ (−1, 1)^d, mapped affinely onto [low, high]. Trained by the
// deterministic policy gradient ∇_θ J ≈ ∇_θ μ(s) ∇_a Q(s, a)|_{a=μ(s)}
// (Silver et al. 2014, eq. 9) with Adam.
#pragma once

#include <rl/nn/adam.hpp>
#include <rl/nn/mlp.hpp>
#include <rl/pg/optimizer.hpp>
#include <rl/sdk.hpp>
#include <span>
#include <vector>

namespace rl::pg {

class DeterministicPolicy {
 public:
  DeterministicPolicy(const sdk::Space& observation, const sdk::Space& action,
                      const std::vector<int>& hidden, nn::Activation activation, double lr,
                      StepRule rule, sdk::Rng& rng);

  // a = low + (y + 1)(high − low)/2 with y = tanh(net(s)).
  void act(std::span<const double> s, std::span<double> a);

  // One Adam ascent step on Q(s, μ(s, θ)) given dq_da = ∇_a Q(s, a) at a = μ(s).
  void update(std::span<const double> s, std::span<const double> dq_da);

  const std::vector<double>& half_range() const { return half_range_; }
  nn::Mlp<double>& network() { return net_; }

  void save(sdk::ByteWriter& out) const;
  void load(sdk::ByteReader& in);

 private:
  nn::Mlp<double> net_;
  Optimizer opt_;
  std::vector<double> low_, half_range_;
  nn::Matrix<double> dy_;
};

}  // namespace rl::pg
