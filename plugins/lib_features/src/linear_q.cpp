#include <algorithm>
#include <rl/features/linear_q.hpp>
#include <rl/sdk/error.hpp>

namespace rl::features {

LinearQ::LinearQ(size_t d, size_t actions, double initial_weight)
    : d_(d), actions_(actions), w_(d * actions, initial_weight) {
  if (d == 0 || actions == 0)
    throw sdk::invalid_argument("linear q: needs at least one feature and one action");
}

double LinearQ::max_q(const FeatureVector& x) const {
  double best = q(x, 0);
  for (size_t a = 1; a < actions_; ++a) best = std::max(best, q(x, a));
  return best;
}

size_t LinearQ::greedy(const FeatureVector& x, sdk::Rng& rng) const {
  double best = q(x, 0);
  size_t best_a = 0, ties = 1;
  for (size_t a = 1; a < actions_; ++a) {
    const double qa = q(x, a);
    if (qa > best) {
      best = qa;
      best_a = a;
      ties = 1;
    } else if (qa == best && rng.below(++ties) == 0) {
      best_a = a;  // reservoir choice: each tied action kept with probability 1/ties
    }
  }
  return best_a;
}

}  // namespace rl::features
