#include <algorithm>
#include <cmath>
#include <rl/tabular/epsilon_schedule.hpp>

namespace rl::tabular {

double EpsilonSchedule::at(uint64_t k) const {
  const double kk = static_cast<double>(k);
  switch (kind) {
    case EpsilonScheduleKind::Constant:
      return epsilon;
    case EpsilonScheduleKind::Linear:
      return std::max(epsilon_min, epsilon - decay * kk);
    case EpsilonScheduleKind::Exponential:
      return std::max(epsilon_min, epsilon * std::pow(decay, kk));
  }
  return epsilon;
}

}  // namespace rl::tabular
