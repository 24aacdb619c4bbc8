// ε as a function of k, the number of training episodes begun before this one.
//   constant:    ε_k = ε
//   linear:      ε_k = max(ε_min, ε − decay · k)
//   exponential: ε_k = max(ε_min, ε · decay^k)
#pragma once

#include <cstdint>

namespace rl::tabular {

enum class EpsilonScheduleKind { Constant, Linear, Exponential };

// Built from the parameters (ControlParams::schedule), which hold the defaults.
struct EpsilonSchedule {
  EpsilonScheduleKind kind;
  double epsilon;
  double decay;
  double epsilon_min;

  double at(uint64_t k) const;
};

}  // namespace rl::tabular
