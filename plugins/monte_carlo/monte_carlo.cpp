#include "monte_carlo.hpp"

namespace rl::mc {

MonteCarlo::MonteCarlo(const sdk::Params& params, const sdk::Space& observation,
                       const sdk::Space& action, const sdk::Host& host, uint64_t seed)
    : MonteCarlo(Config::schema.read(params, "monte_carlo"), observation, action, host, seed) {}

MonteCarlo::MonteCarlo(const Config& config, const sdk::Space& observation,
                       const sdk::Space& action, const sdk::Host& host, uint64_t seed)
    : ControlAgent("monte_carlo", "mean_abs_return_error", config, host, observation, action, seed),
      first_visit_(config.first_visit),
      first_t_(q_.states() * q_.actions(), 0),
      seen_in_(q_.states() * q_.actions(), 0) {
  episode_.reserve(1024);
}

void MonteCarlo::begin_episode(bool training) {
  ControlAgent::begin_episode(training);
  episode_.clear();
}

// "Generate an episode following π: S_0, A_0, R_1, ..., S_{T−1}, A_{T−1}, R_T"
// (π ε-greedy in Q, so ε-soft; act is the base's).
void MonteCarlo::observe_discrete(const sdk::DiscreteTransition& transition) {
  episode_.push_back({s_ * q_.actions() + a_, transition.reward});
}

void MonteCarlo::end_episode(rl_episode_end_t reason) {
  if (training() && reason != RL_EPISODE_ABORTED) learn_from_episode();
  episode_.clear();
  ControlAgent::end_episode(reason);
}

void MonteCarlo::learn_from_episode() {
  const uint64_t T = episode_.size();
  ++stamp_;
  for (uint64_t t = 0; t < T; ++t) {
    const uint64_t sa = episode_[t].sa;
    if (seen_in_[sa] != stamp_) {
      seen_in_[sa] = stamp_;
      first_t_[sa] = t;
    }
  }
  double g = 0.0;  // G ← 0
  double* q = q_.data().data();
  for (uint64_t t = T; t-- > 0;) {  // t = T−1, T−2, ..., 0
    const uint64_t sa = episode_[t].sa;
    g = gamma_ * g + episode_[t].reward;  // G ← γG + R_{t+1}
    // "Unless the pair S_t, A_t appears in S_0, A_0, ..., S_{t−1}, A_{t−1}"
    if (first_visit_ && first_t_[sa] != t) continue;
    // "Append G to Returns(S_t, A_t); Q(S_t, A_t) ← average(Returns(S_t, A_t))",
    // incrementally: Q ← Q + (1/N)(G − Q) (S&B eq. 2.3), or a constant α.
    const double error = g - q[sa];
    q[sa] += alpha_.next(sa) * error;
    record_error(error);
  }
}

}  // namespace rl::mc
