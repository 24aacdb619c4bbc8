// eval_summary.hpp — the periodic evaluations and the evaluated agent in
// summary.json (results.cpp).
#pragma once

#include <nlohmann/json.hpp>
#include <rl/host/runner.hpp>

namespace rl::host {

// Adds "periodic_eval" (with [eval] every_steps / every_episodes) and
// "evaluated_agent" (which agent state the final evaluation used) to `j`.
void add_eval_summary(nlohmann::ordered_json& j, const RunResult& r);

}  // namespace rl::host
