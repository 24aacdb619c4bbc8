// The parameters shared by the tabular control agents (Monte Carlo, SARSA,
// Q-learning, Expected SARSA): the members of ControlParams, each declared
// once in control_rows(), which every agent's Config (a ControlParams) joins
// into its schema. Names and defaults are the ones users type (issue 2,
// "Names users will type").
#pragma once

#include <optional>
#include <rl/sdk.hpp>
#include <rl/tabular/epsilon_schedule.hpp>
#include <rl/tabular/step_size.hpp>

namespace rl::tabular {

// The names of StepSizeKind and EpsilonScheduleKind, in their order.
inline constexpr const char* kStepSizes[] = {"constant", "inverse_count", nullptr};
inline constexpr const char* kEpsilonSchedules[] = {"constant", "linear", "exponential", nullptr};

struct ControlParams {
  double gamma;                          // discount γ
  double alpha;                          // the constant step size α
  StepSizeKind step_size;                // constant α or 1/N(s, a)
  double epsilon;                        // ε in the first training episode
  EpsilonScheduleKind epsilon_schedule;  // how ε decays over training episodes
  std::optional<double> epsilon_decay;   // its amount or factor per episode
  double epsilon_min;                    // the floor of a decaying ε
  double initial_q;                      // every q(s, a) before learning

  // ε as a function of the training episodes begun.
  EpsilonSchedule schedule() const {
    return {epsilon_schedule, epsilon, epsilon_decay.value_or(0.0), epsilon_min};
  }

  // Checks what the rows cannot (each row is checked when the schema reads
  // the parameters): alpha > 0 for a constant step size; initial_q finite;
  // epsilon_decay given for a decaying schedule, and > 0 for the exponential
  // one; epsilon_min <= epsilon. Throws sdk::invalid_argument naming `agent`;
  // warns through `host` that epsilon_decay is ignored by a constant schedule.
  void validate(const char* agent, const sdk::Host& host) const;
};

// The rows of ControlParams, in the order the agents list them;
// `step_size_default` is the agent's own (1/N for Monte Carlo).
constexpr auto control_rows(StepSizeKind step_size_default) {
  using sdk::param;
  return sdk::rows(
      param("gamma", &ControlParams::gamma, 0.99).range(0, 1).doc("Discount factor γ."),
      param("alpha", &ControlParams::alpha, 0.1)
          .range(0, 1)
          .doc("Constant step size α (> 0), used when step_size = \"constant\"."),
      param("step_size", &ControlParams::step_size, step_size_default)
          .choices(kStepSizes)
          .doc("\"constant\" (α) or \"inverse_count\" (α = 1/N(s,a), a sample average)."),
      param("epsilon", &ControlParams::epsilon, 0.1)
          .range(0, 1)
          .doc("Exploration ε of the ε-greedy policy (its value in the first training episode)."),
      param("epsilon_schedule", &ControlParams::epsilon_schedule, EpsilonScheduleKind::Constant)
          .choices(kEpsilonSchedules)
          .doc("\"constant\", \"linear\" (ε − decay·k) or \"exponential\" (ε·decay^k), k = "
               "episodes so far, never below epsilon_min."),
      param("epsilon_decay", &ControlParams::epsilon_decay)
          .range(0, 1)
          .doc("Required by a decaying schedule: the amount (linear) or factor (exponential) per "
               "episode."),
      param("epsilon_min", &ControlParams::epsilon_min, 0.01)
          .range(0, 1)
          .doc("Floor of a decaying ε."),
      param("initial_q", &ControlParams::initial_q, 0.0)
          .doc("Initial value of every q(s, a) (optimistic values encourage exploration)."));
}

}  // namespace rl::tabular
