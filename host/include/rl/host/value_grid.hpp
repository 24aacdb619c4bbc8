// rl/host/value_grid.hpp — a tabular agent's values and greedy actions drawn
// as the environment's grid: what `rlhost run` prints at the end of a
// tabular run and writes to values.txt.
#pragma once

#include <rl/plugin.h>

#include <optional>
#include <rl/host/runner.hpp>
#include <string>

namespace rl::host {

// The grid of an environment with `states` discrete states, read from its
// ANSI render (RL_EXT_ENV_RENDER_ANSI; called once, in its current state):
// with the escape sequences removed, the first lines of equal width W, R of
// them, with R × W = states, state s at row s / W, column s % W. The arrows
// come from its tabular model (RL_EXT_ENV_TABULAR_MODEL) when it has one:
// each action's mean move to a neighbouring cell over all states, snapped
// to ↑ → ↓ ← when one axis dominates (· when it never moves); otherwise the
// action's number. A state where every action is the model's terminal
// self-loop is `ended`. std::nullopt when the environment has no ANSI
// render or it draws no such grid. Throws PluginError when a call fails.
std::optional<ValueGrid> value_grid(const rl_env_t* env, const std::string& env_name,
                                    uint64_t states, const rl_space_t& action_space);

// values.txt: the legend, then either the grid (each cell: the
// environment's character, v(s) to 4 significant digits, the greedy action's
// arrow; ended cells only their character) or, without a grid, one line per
// state. "" when the result has no tabular values.
std::string draw_values(const RunResult& result);

}  // namespace rl::host
