// The tabular model against `step`: sampled transitions must follow the
// model's probabilities (rlhost check's env.model_step; docs/check.md).
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <string>

namespace rl::host::check {

// The test's constants, stated once (docs/check.md quotes them).
constexpr double kModelFalseAlarm = 1e-6;       // of the whole check, Bonferroni over rows
constexpr uint64_t kModelSamples = 2000;        // steps sampled per (state, action)
constexpr uint64_t kModelStepBudget = 2000000;  // steps at most, over every row
constexpr double kModelMinExpected = 5.0;       // pooled until every cell expects this many

struct ModelStepResult {
  bool ok = true;
  std::string detail;
};

// Samples `step` from every (state, action) reachable from the reset
// distribution within the budget (episodes from reset with seeds derived
// from `seed`, choosing at each visit of s the action of s sampled least so
// far, or once all are sampled, the action the model says leads soonest to
// a state still short of samples) and compares each row with the model: a transition the model
// gives probability 0 fails at once, a deterministic row must match exactly, and a row with several
// outcomes passes a Pearson chi-square goodness-of-fit test at level kModelFalseAlarm / (rows
// tested).
ModelStepResult check_model_against_step(const rl_env_t& env, const rl_env_tabular_model_t& model,
                                         uint64_t states, uint64_t actions, uint64_t seed);

// The upper-tail critical value c of the chi-square distribution with `df`
// degrees of freedom: P(X > c) = alpha. Exposed for tests.
double chi_square_critical(unsigned df, double alpha);
// P(X > x) for X chi-square with `df` degrees of freedom.
double chi_square_survival(unsigned df, double x);

}  // namespace rl::host::check
