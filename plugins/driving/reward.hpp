// The lane-keeping reward, term by term:
//   r = c0 - c_rho |rho - radius| - c_psi psi^2 - c_u |u - u_exp|
//         - c_delta (delta/max_steer)^2 - c_a (a_x/max_accel)^2 - I_fail
#pragma once

#include <cmath>

#include "driving_config.hpp"

namespace rl::driving {

struct RewardTerms {
  double alive, lateral, heading, speed, steer, accel, fail;
  double total() const { return alive - lateral - heading - speed - steer - accel - fail; }
};

// `d_rho`, `psi`, `d_u` of the state reached; `steer`, `accel` the action in [-1, 1].
inline RewardTerms reward_terms(const RewardWeights& w, double d_rho, double psi, double d_u,
                                double steer, double accel, bool failed) {
  return {w.c0,
          w.c_rho * std::abs(d_rho),
          w.c_psi * psi * psi,
          w.c_u * std::abs(d_u),
          w.c_delta * steer * steer,
          w.c_a * accel * accel,
          failed ? w.fail_penalty : 0.0};
}

}  // namespace rl::driving
