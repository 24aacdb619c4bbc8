// rlhost eval — evaluates a run's saved agent again, without training.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <rl/host/errors.hpp>
#include <rl/host/results.hpp>
#include <rl/host/run.hpp>
#include <rl/host/run_folder.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/saved_agent.hpp>
#include <rl/host/scenario.hpp>
#include <rl/isolation/isolated_source.hpp>

#include "commands.hpp"

namespace fs = std::filesystem;

namespace rl::cli {

namespace {

const char* const kEvalHelp =
    R"(usage: rlhost eval RUN_DIR [--episodes N] [--seed S] [--render[=N]] [--set KEY=VALUE]...
                   [--state FILE] [--out DIR] [--isolate] [--quiet]

Evaluates the agent a run saved, without training: loads RUN_DIR/scenario.toml
(the scenario as the run resolved it) and the saved agent state, plays the
scenario's evaluation episodes and writes DIR (default RUN_DIR/eval/) as run
does: summary.json (train figures 0, "evaluated_agent" naming the state file),
episodes.csv, PNGs, scenario.toml. Only the scenario's eval.* expectations are
checked. With the run's seed and episodes it gives the run's own evaluation
result. The saved state is agent-best.state when the run had [eval] keep =
"best", agent.state otherwise (--set eval.keep=last picks agent.state).

  --episodes N        evaluation episodes (eval.episodes)
  --seed S            another seed: other evaluation episodes (train.seed)
  --render[=N]        PNGs of the first N evaluation episodes
  --set KEY=VALUE     override a scenario key, e.g. env.params.slippery=true;
                      the agent (agent.*) cannot change, and the environment's
                      spaces must stay those the agent was trained on
  --state FILE        evaluate this state file instead
  --out DIR           where the results go
  --isolate           run the agent in a sandboxed worker
  --quiet             no summary on stdout
)";

bool sets_agent(const std::string& key) {
  const std::string first = key.substr(0, key.find('.'));
  return first == "agent" || first == "\"agent\"";
}

// The folder must hold a run: scenario.toml beside its state files.
std::string scenario_in(const std::string& run_dir) {
  if (!fs::is_directory(run_dir)) throw host::UsageError("eval: '" + run_dir + "' is not a folder");
  const std::string path = (fs::path(run_dir) / "scenario.toml").string();
  if (fs::exists(path)) return path;
  for (const auto& e : fs::directory_iterator(run_dir))
    if (e.is_directory() && e.path().filename().string().rfind("seed-", 0) == 0)
      throw host::UsageError("eval: '" + run_dir +
                             "' holds several seeds' runs; give one of them, e.g. " +
                             e.path().string());
  throw host::UsageError("eval: '" + run_dir +
                         "' holds no scenario.toml: it is not a run folder written by rlhost run");
}

std::vector<host::ExpectationResult> eval_expectations(const host::Scenario& s,
                                                       const host::RunResult& r) {
  host::Scenario only = s;
  only.expect.clear();
  for (const auto& e : s.expect)
    if (e.figure.rfind("eval.", 0) == 0) only.expect.push_back(e);
  return host::check_expectations(only, r);
}

void print(const host::Scenario& s, const host::RunResult& r,
           const std::vector<host::ExpectationResult>& expectations, bool passed,
           const std::string& out_dir) {
  std::printf("scenario  %s (seed %llu)\n", s.name.c_str(),
              static_cast<unsigned long long>(s.seed));
  std::printf("agent     %s from %s (%lld training steps, %lld episodes)\n", r.agent_id.c_str(),
              r.evaluated_agent->source.c_str(), static_cast<long long>(r.evaluated_agent->steps),
              static_cast<long long>(r.evaluated_agent->episodes));
  std::printf("eval      %lld episodes, return %.4f ± %.4f, length %.1f\n",
              static_cast<long long>(r.eval.episodes), r.eval.mean_return, r.eval.std_return,
              r.eval.mean_length);
  for (size_t i = 0; i < r.metric_names.size(); ++i)
    std::printf("          %s = %.4f\n", r.metric_names[i].c_str(), r.eval.metric_means[i]);
  for (const auto& e : expectations)
    std::printf("expect    %-28s %-12s %s\n", e.expectation.figure.c_str(),
                host::format_number(e.value).c_str(), e.passed ? "pass" : "FAIL");
  std::printf("result    %s -> %s\n", passed ? "PASSED" : "FAILED", out_dir.c_str());
}

}  // namespace

int cmd_eval(Args& args, const Globals& globals) {
  std::string run_dir, out_dir, state_file;
  std::vector<host::Override> overrides;
  host::RunOptions options;
  bool quiet = false, isolate = false;
  while (!args.done()) {
    if (auto v = args.option("--out")) {
      out_dir = *v;
    } else if (auto v = args.option("--episodes")) {
      const uint64_t n = parse_count("--episodes", *v);
      if (n == 0) throw host::UsageError("--episodes needs at least 1");
      overrides.push_back({"eval.episodes", std::to_string(n)});
    } else if (auto v = args.option("--seed")) {
      overrides.push_back({"train.seed", std::to_string(parse_count("--seed", *v))});
    } else if (auto v = args.option("--set")) {
      host::Override o = host::parse_override(*v);
      if (sets_agent(o.key))
        throw host::UsageError("eval: --set " + o.key +
                               ": the saved agent is evaluated as it was trained; its plugin and "
                               "parameters cannot change (the environment's may)");
      overrides.push_back(o);
    } else if (auto v = args.option("--state")) {
      state_file = *v;
    } else if (args.flag("--render")) {
      options.render_episodes = 1;
    } else if (auto v = args.option("--render")) {
      options.render_episodes = static_cast<int>(parse_count("--render", *v));
    } else if (args.flag("--isolate")) {
      isolate = true;
    } else if (args.flag("--help") || args.flag("-h")) {
      std::fputs(kEvalHelp, stdout);
      return host::kExitPassed;
    } else if (args.flag("--quiet") || args.flag("-q")) {
      quiet = true;
    } else if (args.peek().rfind("-", 0) == 0) {
      throw host::UsageError("eval: unknown option '" + args.peek() +
                             "' (--episodes, --seed, --render, --set, --state, --out, --isolate, "
                             "--quiet)");
    } else if (run_dir.empty()) {
      run_dir = args.next();
    } else {
      throw host::UsageError("eval takes one run folder; also got '" + args.peek() + "'");
    }
  }
  if (run_dir.empty()) throw host::UsageError("eval needs a run folder: rlhost eval RUN_DIR");

  host::Scenario scenario = host::load_scenario(scenario_in(run_dir), overrides);
  if (state_file.empty()) {
    const fs::path best = fs::path(run_dir) / "agent-best.state";
    state_file =
        (scenario.eval_keep_best && fs::exists(best) ? best : fs::path(run_dir) / "agent.state")
            .string();
    if (!fs::exists(state_file))
      throw host::UsageError("eval: '" + run_dir +
                             "' holds no agent.state: its agent has no state extension, so "
                             "its trained state was not kept");
  }
  const host::SavedAgent saved = host::read_saved_agent(state_file);
  if (scenario.eval_episodes < 1)
    throw host::UsageError("eval: the scenario has no evaluation episodes; give --episodes N");
  // Nothing is trained: no periodic evaluations.
  scenario.eval_every_steps = scenario.eval_every_episodes = 0;
  scenario.eval_keep_best = false;
  if (out_dir.empty()) out_dir = (fs::path(run_dir) / "eval").string();

  options.progress = !quiet && ::isatty(STDERR_FILENO);
  host::Registry registry(globals.plugin_path);
  if (isolate || scenario.isolate_agent)
    options.agent_source = std::make_shared<isolation::IsolatedAgents>(registry.search_path(),
                                                                       isolation::run_limits());
  host::Run run(scenario, registry, options);
  run.restore_agent(saved, state_file);
  run.evaluate();
  const host::RunResult result = std::move(run).result();
  const auto expectations = eval_expectations(scenario, result);
  bool passed = true;
  for (const auto& e : expectations) passed = passed && e.passed;
  host::write_results(out_dir, scenario, result, expectations, passed);
  host::write_scenario_copy(out_dir, scenario, std::nullopt);
  if (!quiet) print(scenario, result, expectations, passed, out_dir);
  return passed ? host::kExitPassed : host::kExitExpectationFailed;
}

}  // namespace rl::cli
