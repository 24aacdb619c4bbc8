// The parameter schema shared by the tabular control agents, as a list of
// rl_param_spec_t initialisers; `step_size_default` is a TOML string literal.
// Names and defaults are written as users type them in a scenario: names are
// the book's symbols spelled out in lower_snake_case (alpha, gamma, epsilon),
// choices are lower-case words, defaults are TOML literals.
#pragma once

#include <rl/plugin.h>

namespace rl::tabular::schema {
inline constexpr const char* step_sizes[] = {"constant", "inverse_count", nullptr};
inline constexpr const char* epsilon_schedules[] = {"constant", "linear", "exponential", nullptr};
}  // namespace rl::tabular::schema

#define RL_TABULAR_CONTROL_PARAMS(step_size_default)                                          \
  {"gamma", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.99", nullptr,        \
   "Discount factor γ."},                                                                     \
  {"alpha", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.1", nullptr,          \
   "Constant step size α (> 0), used when step_size = \"constant\"."},                        \
  {"step_size", RL_PARAM_STRING, 0, 0, 0, step_size_default,                                   \
   ::rl::tabular::schema::step_sizes,                                                         \
   "\"constant\" (α) or \"inverse_count\" (α = 1/N(s,a), a sample average)."},                \
  {"epsilon", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.1", nullptr,        \
   "Exploration ε of the ε-greedy policy (its value in the first training episode)."},        \
  {"epsilon_schedule", RL_PARAM_STRING, 0, 0, 0, "\"constant\"",                               \
   ::rl::tabular::schema::epsilon_schedules,                                                  \
   "\"constant\", \"linear\" (ε − decay·k) or \"exponential\" (ε·decay^k), k = episodes so "  \
   "far, never below epsilon_min."},                                                          \
  {"epsilon_decay", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, nullptr,         \
   nullptr,                                                                                   \
   "Required by a decaying schedule: the amount (linear) or factor (exponential) per "        \
   "episode."},                                                                               \
  {"epsilon_min", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.01", nullptr,   \
   "Floor of a decaying ε."},                                                                 \
  {"initial_q", RL_PARAM_REAL, 0, 0, 0, "0.0", nullptr,                                        \
   "Initial value of every q(s, a) (optimistic values encourage exploration)."}
