// rl/nn/replay_buffer.hpp — a uniform experience replay buffer (Lin 1992;
// Mnih et al. 2015): a ring of the last `capacity` transitions
// (s, a, r, s', terminated), sampled uniformly with replacement.
#pragma once

#include <rl/nn/types.hpp>
#include <rl/sdk/random.hpp>
#include <rl/sdk/serialize.hpp>
#include <span>

namespace rl::nn {

template <class T>
class ReplayBuffer {
 public:
  // One sampled minibatch, one column per transition.
  struct Batch {
    Matrix<T> observations;       // observation_size × n
    Matrix<T> actions;            // action_size × n
    RowVector<T> rewards;         // 1 × n
    Matrix<T> next_observations;  // observation_size × n
    RowVector<T> terminated;      // 1 where s' is terminal (no bootstrap), else 0
  };

  ReplayBuffer() = default;
  // Storage grows geometrically up to `capacity` columns (no up-front allocation of all of it).
  ReplayBuffer(Index observation_size, Index action_size, Index capacity);

  // Stores a transition; once full, overwrites the oldest. A truncated episode
  // end is stored with terminated = false: its s' is bootstrapped.
  void add(std::span<const double> observation, std::span<const double> action, double reward,
           std::span<const double> next_observation, bool terminated);

  // n indices drawn uniformly from [0, size) with rng.below; `out` is resized
  // on the first call and reused after. Requires size() ≥ 1.
  void sample(Index n, sdk::Rng& rng, Batch& out) const;

  Index size() const { return size_; }
  Index capacity() const { return capacity_; }
  Index observation_size() const { return observation_size_; }
  Index action_size() const { return action_size_; }
  void clear() { size_ = next_ = 0; }

  // Contents in insertion order-independent form (ring position kept), so that
  // a loaded buffer continues exactly.
  void save(sdk::ByteWriter& out) const;
  void load(sdk::ByteReader& in);

 private:
  void grow_for(Index columns);

  Index observation_size_ = 0, action_size_ = 0, capacity_ = 0;
  Index size_ = 0, next_ = 0;
  Matrix<T> observations_, actions_, next_observations_;
  RowVector<T> rewards_, terminated_;
};

extern template class ReplayBuffer<float>;
extern template class ReplayBuffer<double>;

}  // namespace rl::nn
