#include <cmath>
#include <cstddef>
#include <rl/tabular/control_params.hpp>
#include <string>

namespace rl::tabular {

void ControlParams::validate(const char* agent, const sdk::Host& host) const {
  if (step_size == StepSizeKind::Constant && !(alpha > 0.0))
    sdk::bad_param(agent, "alpha", alpha,
                   "would never learn; a constant step size needs 0 < alpha <= 1");
  if (!std::isfinite(initial_q))
    sdk::bad_param(agent, "initial_q", initial_q, "must be a finite number");

  if (epsilon_schedule == EpsilonScheduleKind::Constant) {
    if (epsilon_decay)
      host.log(RL_LOG_WARNING, std::string(agent) +
                                   ": epsilon_decay is ignored because epsilon_schedule = "
                                   "'constant'");
    return;
  }
  if (!epsilon_decay)
    sdk::bad_param(
        agent, "epsilon_schedule",
        std::string("'") + kEpsilonSchedules[static_cast<size_t>(epsilon_schedule)] + "'",
        "needs epsilon_decay (linear: the amount subtracted per episode, e.g. 0.001; "
        "exponential: the factor per episode, e.g. 0.995)");
  if (epsilon_schedule == EpsilonScheduleKind::Exponential && !(*epsilon_decay > 0.0))
    sdk::bad_param(agent, "epsilon_decay", *epsilon_decay,
                   "with the exponential schedule must lie in (0, 1]");
  if (epsilon_min > epsilon)
    sdk::bad_param(agent, "epsilon_min", epsilon_min,
                   "exceeds epsilon = " + sdk::format_number(epsilon) +
                       "; a decaying schedule needs epsilon_min <= epsilon");
}

}  // namespace rl::tabular
