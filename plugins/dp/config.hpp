// The hyper-parameters of the DP agents, each declared once: the planning
// rows shared by all three, and the policy that policy_evaluation evaluates.
#pragma once

#include <cstdint>
#include <optional>
#include <rl/sdk.hpp>
#include <vector>

namespace rl::dp {

struct PlanningParams {
  double gamma;            // discount γ
  double tolerance;        // θ: stop when a sweep changes no value by θ or more
  int64_t max_iterations;  // sweeps allowed per evaluation / for value iteration

  // Checks what the rows cannot: tolerance > 0 (each row is checked when the
  // schema reads the parameters). Throws sdk::invalid_argument naming `agent`.
  void validate(const char* agent) const;
};

constexpr auto kPlanningRows = sdk::rows(
    sdk::param("gamma", &PlanningParams::gamma, 0.9).range(0, 1).doc("Discount factor γ."),
    sdk::param("tolerance", &PlanningParams::tolerance, 1e-10)
        .min(0)
        .doc("θ: sweeps stop when no state value changes by this much or more (must be > 0)."),
    sdk::param("max_iterations", &PlanningParams::max_iterations, 100000)
        .min(1)
        .doc("Most sweeps allowed (per policy evaluation); not converging by then is an error."));

// policy_iteration and value_iteration.
struct PlanningConfig : PlanningParams {
  static constexpr auto schema = sdk::schema<PlanningConfig>(kPlanningRows);
};

// policy_evaluation.
struct EvaluationConfig : PlanningParams {
  std::optional<std::vector<int64_t>> policy;  // one action per state; required (checked
                                               // against the model, which says how many)

  static constexpr auto schema = sdk::schema<EvaluationConfig>(
      sdk::param("policy", &EvaluationConfig::policy)
          .min(0)
          .doc("Required: the policy to evaluate, one action per state ([a0, a1, ...])."),
      kPlanningRows);
};

}  // namespace rl::dp
