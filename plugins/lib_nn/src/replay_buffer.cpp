#include <algorithm>
#include <rl/nn/replay_buffer.hpp>
#include <rl/nn/serialize.hpp>
#include <rl/sdk/error.hpp>
#include <string>

namespace rl::nn {

template <class T>
ReplayBuffer<T>::ReplayBuffer(Index observation_size, Index action_size, Index capacity)
    : observation_size_(observation_size), action_size_(action_size), capacity_(capacity) {
  if (capacity < 1)
    throw sdk::invalid_argument("replay buffer: capacity " + std::to_string(capacity) +
                                " (must be >= 1)");
}

template <class T>
void ReplayBuffer<T>::grow_for(Index columns) {
  if (columns <= observations_.cols()) return;
  const Index cols = std::min(capacity_, std::max<Index>(columns, 2 * observations_.cols() + 1024));
  observations_.conservativeResize(observation_size_, cols);
  actions_.conservativeResize(action_size_, cols);
  next_observations_.conservativeResize(observation_size_, cols);
  rewards_.conservativeResize(cols);
  terminated_.conservativeResize(cols);
}

template <class T>
void ReplayBuffer<T>::add(std::span<const double> observation, std::span<const double> action,
                          double reward, std::span<const double> next_observation,
                          bool terminated) {
  if (static_cast<Index>(observation.size()) != observation_size_ ||
      static_cast<Index>(next_observation.size()) != observation_size_ ||
      static_cast<Index>(action.size()) != action_size_)
    throw sdk::invalid_argument("replay buffer: transition of the wrong size");
  grow_for(next_ + 1);
  const Index k = next_;
  for (Index i = 0; i < observation_size_; ++i) {
    observations_(i, k) = static_cast<T>(observation[i]);
    next_observations_(i, k) = static_cast<T>(next_observation[i]);
  }
  for (Index i = 0; i < action_size_; ++i) actions_(i, k) = static_cast<T>(action[i]);
  rewards_(k) = static_cast<T>(reward);
  terminated_(k) = terminated ? T(1) : T(0);
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

template <class T>
void ReplayBuffer<T>::sample(Index n, sdk::Rng& rng, Batch& out) const {
  if (size_ < 1)
    throw sdk::Error(RL_STATUS_CALL_ORDER, "replay buffer: sample from an empty buffer");
  if (out.observations.rows() != observation_size_ || out.observations.cols() != n) {
    out.observations.resize(observation_size_, n);
    out.actions.resize(action_size_, n);
    out.next_observations.resize(observation_size_, n);
    out.rewards.resize(n);
    out.terminated.resize(n);
  }
  for (Index j = 0; j < n; ++j) {
    const auto k = static_cast<Index>(rng.below(static_cast<uint64_t>(size_)));
    out.observations.col(j) = observations_.col(k);
    out.actions.col(j) = actions_.col(k);
    out.next_observations.col(j) = next_observations_.col(k);
    out.rewards(j) = rewards_(k);
    out.terminated(j) = terminated_(k);
  }
}

template <class T>
void ReplayBuffer<T>::save(sdk::ByteWriter& out) const {
  out.pod<int64_t>(observation_size_);
  out.pod<int64_t>(action_size_);
  out.pod<int64_t>(capacity_);
  out.pod<int64_t>(size_);
  out.pod<int64_t>(next_);
  // Only the filled columns: the first size_ of the storage.
  const Matrix<T> o = observations_.leftCols(size_), a = actions_.leftCols(size_),
                  s = next_observations_.leftCols(size_);
  const RowVector<T> r = rewards_.leftCols(size_), d = terminated_.leftCols(size_);
  save_matrix(out, o);
  save_matrix(out, a);
  save_matrix(out, s);
  save_matrix(out, r);
  save_matrix(out, d);
}

template <class T>
void ReplayBuffer<T>::load(sdk::ByteReader& in) {
  const auto obs = in.pod<int64_t>(), act = in.pod<int64_t>(), cap = in.pod<int64_t>();
  if (obs != observation_size_ || act != action_size_ || cap != capacity_)
    throw sdk::invalid_argument(
        "checkpoint: the replay buffer was saved with other sizes or capacity "
        "(different parameters?)");
  const auto size = in.pod<int64_t>(), next = in.pod<int64_t>();
  if (size < 0 || size > capacity_ || next < 0 || next >= capacity_)
    throw sdk::Error(RL_STATUS_IO, "checkpoint: corrupt replay buffer counters");
  load_matrix_resize(in, observations_);
  load_matrix_resize(in, actions_);
  load_matrix_resize(in, next_observations_);
  load_matrix_resize(in, rewards_);
  load_matrix_resize(in, terminated_);
  if (observations_.cols() != size || rewards_.cols() != size || actions_.cols() != size ||
      next_observations_.cols() != size || terminated_.cols() != size)
    throw sdk::Error(RL_STATUS_IO, "checkpoint: corrupt replay buffer contents");
  size_ = size;
  next_ = next;
}

template class ReplayBuffer<float>;
template class ReplayBuffer<double>;

}  // namespace rl::nn
