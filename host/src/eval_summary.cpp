#include "eval_summary.hpp"

#include <cmath>

namespace rl::host {

namespace {

nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void add_eval_summary(nlohmann::ordered_json& j, const RunResult& r) {
  using json = nlohmann::ordered_json;
  if (r.periodic_eval) {
    const PeriodicEvalInfo& p = *r.periodic_eval;
    json pe;
    pe["every_steps"] = p.every_steps > 0 ? json(p.every_steps) : json(nullptr);
    pe["every_episodes"] = p.every_episodes > 0 ? json(p.every_episodes) : json(nullptr);
    pe["evaluations"] = p.rows.size();
    pe["file"] = "evals.csv";
    pe["wall_seconds"] = number(p.wall_seconds);
    pe["keep"] = p.keep_best ? "best" : "last";
    const EvalRow* best = nullptr;
    for (const auto& row : p.rows)
      if (best == nullptr || row.mean_return > best->mean_return) best = &row;
    if (best != nullptr) {
      json b;
      b["steps"] = best->steps;
      b["episodes"] = best->episodes;
      b["mean_return"] = number(best->mean_return);
      pe["best"] = b;
    }
    j["periodic_eval"] = pe;
  }
  if (r.evaluated_agent) {
    const EvaluatedAgent& a = *r.evaluated_agent;
    json e;
    e["source"] = a.source;
    e["train_steps"] = a.steps;
    e["train_episodes"] = a.episodes;
    e["periodic_mean_return"] =
        a.periodic_mean_return ? number(*a.periodic_mean_return) : json(nullptr);
    j["evaluated_agent"] = e;
  }
}

}  // namespace rl::host
