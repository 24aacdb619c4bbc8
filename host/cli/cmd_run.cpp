// rlhost run — train, evaluate, write results, check expectations.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <rl/host/checkpoint.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/interrupt.hpp>
#include <rl/host/multi_seed.hpp>
#include <rl/host/results.hpp>
#include <rl/host/run.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/scenario.hpp>
#include <rl/host/value_grid.hpp>
#include <rl/isolation/isolated_source.hpp>

#include "commands.hpp"

namespace rl::cli {

namespace {

const char* const kRunHelp =
    R"(usage: rlhost run SCENARIO.toml [--out DIR] [--seed N | --seeds N] [--set KEY=VALUE]...
                  [--agent FILE.so] [--isolate] [--render[=N]] [--quiet]
                  [--checkpoint-every N] [--halt-after K] [--check-only]
       rlhost run --resume DIR [--halt-after K] [--quiet]

Trains and evaluates as the scenario says, writes DIR (default
runs/<scenario-name>-<seed>/) and checks the scenario's [expect] table.
DIR/episodes.csv grows as the run goes (one line per episode; `tail -f`
works). Ctrl-C (SIGINT) or SIGTERM stops the run at the next episode
boundary: it writes the episodes so far and summary.json with "status":
"interrupted", and exits 130 (SIGINT) or 143 (SIGTERM); a second signal ends
it at once. A plugin failure after the run started also writes what it had
("status": "failed", the reason) before exiting 3.

By default run loads the agent's library into this process, for speed: that
is for code you trust, since a crash or a hang in it is a crash or a hang of
rlhost. --isolate (or [run] isolation = "process" in the scenario) never
loads the agent here: its library is inspected and run in a sandboxed worker
process (rlworker: no network, no exec, resource limits, namespaces where the
kernel allows them), one round trip per call: each call has a 10 s deadline,
the worker 2 GiB of address space and 64 MiB of output, and the run itself no
deadline. The environment and the scoring stay in this process. If the agent
breaks a limit or crashes, the run ends with exit status 3 and a message
naming the verdict (time_limit, idle_limit, memory_limit, output_limit,
security_violation, runtime_error, protocol_error, load_error). rlhost grade
always isolates. A run continued with --resume is isolated as it was started.

  --out DIR           where the results go
  --seed N            the run seed (train.seed)
  --seeds N           seeds 1..N, each into DIR/seed-<s>/, with mean ± std
  --set KEY=VALUE     override a scenario key by its dotted path
  --agent FILE.so     replace the scenario's agent
  --isolate           run the agent in a sandboxed worker (see above)
  --render[=N]        PNGs of the first N evaluation episodes
  --checkpoint-every N, --resume DIR, --halt-after K   checkpoints (see rlhost --help)
  --check-only        load both plugins, check every parameter, create both
                      instances and check the [expect] figure names the host
                      knows before training (train.metrics.<name> of the
                      agent only show after it); train nothing, write
                      nothing, exit 0 (or 2 or 3 as a run would)
  --quiet             no summary on stdout
)";

// A figure for people: 5 significant digits (host::significant).
std::string fig(double x) { return host::significant(x, 5); }

void print_summary(const host::Scenario& scenario, const host::RunResult& result,
                   const std::vector<host::ExpectationResult>& expectations) {
  std::printf("scenario  %s (seed %llu)\n", scenario.name.c_str(),
              static_cast<unsigned long long>(scenario.seed));
  std::printf("env       %s   agent %s\n", result.env_id.c_str(), result.agent_id.c_str());
  const auto& t = result.train;
  std::printf("train     %s episodes, %s steps, %s s, %s steps/s\n", fig(t.episodes).c_str(),
              fig(t.steps).c_str(), host::significant(t.wall_seconds, 4).c_str(),
              fig(t.wall_seconds > 0 ? t.steps / t.wall_seconds : 0.0).c_str());
  const auto& e = result.eval;
  std::printf("eval      %s episodes\n", fig(e.episodes).c_str());
  if (e.episodes > 0) {
    std::printf("          %-24s %12s ± %s\n", "return", fig(e.mean_return).c_str(),
                fig(e.std_return).c_str());
    std::printf("          %-24s %12s\n", "length", fig(e.mean_length).c_str());
    for (size_t i = 0; i < result.metric_names.size(); ++i)
      std::printf("          %-24s %12s\n", result.metric_names[i].c_str(),
                  fig(e.metric_means[i]).c_str());
  }
  for (const auto& x : expectations) {
    std::string bounds;
    if (x.expectation.min) bounds += ">= " + fig(*x.expectation.min);
    if (x.expectation.min && x.expectation.max) bounds += " and ";
    if (x.expectation.max) bounds += "<= " + fig(*x.expectation.max);
    std::printf("expect    %-24s %12s  %s  (%s)\n", x.expectation.figure.c_str(),
                fig(x.value).c_str(), x.passed ? "pass" : "FAIL", bounds.c_str());
  }
}

// What --render wrote, or why it wrote nothing.
void print_renders(const host::RunResult& result, const std::string& out_dir) {
  if (!result.renders_asked) return;
  if (result.renders.empty()) {
    std::printf("render    env '%s' draws no pictures (it has no %s extension); none written\n",
                result.env_id.c_str(), RL_EXT_ENV_RENDER_PNG);
    return;
  }
  std::string names;
  for (const auto& r : result.renders) names += (names.empty() ? "" : ", ") + r.first;
  std::printf("render    %s -> %s\n", names.c_str(), out_dir.c_str());
}

// A run that stopped after it started: write what it has, say so.
int stopped(const host::RunStopped& e, const host::Scenario& scenario, const std::string& dir) {
  host::write_results(dir, scenario, e.partial(), {}, false);
  std::fprintf(
      stderr,
      "rlhost: %s: %s; wrote the %zu finished episodes and summary.json (status %s) to %s\n",
      e.partial().status == "interrupted" ? "run stopped" : "run failed", e.what(),
      e.partial().episodes.size(), e.partial().status.c_str(), dir.c_str());
  return e.exit_status();
}

// One run into DIR (and its checkpoints, when asked for).
int run_one(const host::Scenario& scenario, host::Registry& registry, host::RunOptions options,
            const std::string& out_dir, bool quiet) {
  options.checkpoint_dir = out_dir;
  host::RunResult result;
  try {
    result = host::run_scenario(scenario, registry, options);
  } catch (const host::RunStopped& e) {
    return stopped(e, scenario, out_dir);
  }
  std::vector<host::ExpectationResult> expectations;
  try {
    expectations = host::check_expectations(scenario, result);
  } catch (const host::UsageError& e) {  // a figure that cannot be computed
    result.status = "failed";
    result.reason = e.what();
    host::write_results(out_dir, scenario, result, {}, false);
    throw;
  }
  bool passed = true;
  for (const auto& e : expectations) passed = passed && e.passed;
  host::write_results(out_dir, scenario, result, expectations, passed);

  if (!quiet) {
    print_summary(scenario, result, expectations);
    print_renders(result, out_dir);
    if (result.grid && result.grid->cols <= 40)
      std::printf("\n%s\n", host::draw_values(result).c_str());
    else if (result.values)
      std::printf("values    v(s) and greedy actions: %s/values.txt\n", out_dir.c_str());
    std::printf("result    %s -> %s\n", passed ? "PASSED" : "FAILED", out_dir.c_str());
  }
  return passed ? host::kExitPassed : host::kExitExpectationFailed;
}

// --check-only: everything a run does before its first episode, then stop.
int check_only(const host::Scenario& scenario, host::Registry& registry,
               const host::RunOptions& options, bool quiet) {
  host::RunResult result = host::Run(scenario, registry, options).result();
  const size_t n = result.metric_names.size();
  result.train.metric_means.resize(n);
  result.eval.metric_means.resize(n);
  host::Scenario known;  // the expectations whose figures exist before training
  size_t unchecked = 0;
  for (const auto& e : scenario.expect) {
    bool env_metric = false;
    for (const auto& m : result.metric_names)
      env_metric = env_metric || e.figure == "train.metrics." + m;
    if (e.figure.rfind("train.metrics.", 0) == 0 && !env_metric)
      ++unchecked;  // an agent metric: known only once the agent has trained
    else
      known.expect.push_back(e);
  }
  host::check_expectations(known, result);
  if (!quiet) {
    std::printf("check     %s: env %s, agent %s created; %zu expectation(s) checked",
                scenario.file.c_str(), result.env_id.c_str(), result.agent_id.c_str(),
                known.expect.size());
    if (unchecked > 0) std::printf(", %zu agent metric(s) only known after training", unchecked);
    std::printf("\n");
  }
  return host::kExitPassed;
}

// One run per seed into DIR/seed-<s>/, then DIR/summary.json across seeds.
int run_seeds(const host::Scenario& scenario, host::Registry& registry, host::RunOptions options,
              const std::string& out_dir, bool quiet) {
  options.checkpoint_dir = out_dir;
  size_t finished = 0;
  std::vector<host::SeedRun> runs;
  try {
    runs = host::run_each_seed(scenario, registry, options, [&](const host::SeedRun& run) {
      host::Scenario one = scenario;
      one.seed = run.seed;
      host::write_results(out_dir + "/seed-" + std::to_string(run.seed), one, run.result,
                          run.expectations, run.passed);
      ++finished;
      if (!quiet)
        std::printf("seed %-6llu eval return %12s ± %-10s (%s)\n",
                    static_cast<unsigned long long>(run.seed),
                    fig(run.result.eval.mean_return).c_str(),
                    fig(run.result.eval.std_return).c_str(), run.passed ? "pass" : "FAIL");
    });
  } catch (const host::RunStopped& e) {  // seeds run in order: the one after those finished
    host::Scenario one = scenario;
    one.seed = scenario.seeds.at(finished);
    return stopped(e, one, out_dir + "/seed-" + std::to_string(one.seed));
  }
  const auto checks = host::check_across_seeds(scenario, runs);
  bool passed = true;
  for (const auto& c : checks) passed = passed && c.passed;
  host::write_seed_summary(out_dir, scenario, runs, checks, passed);
  if (!quiet) {
    std::vector<double> returns;
    for (const auto& r : runs) returns.push_back(r.result.eval.mean_return);
    const auto m = host::mean_std(returns);
    std::printf("eval.mean_return across %zu seeds: %s ± %s\n", runs.size(), fig(m.mean).c_str(),
                host::significant(m.std, 3).c_str());
    for (const auto& c : checks) {
      if (c.expectation.per_seed)
        std::printf("expect    %-24s %lld of %zu seeds pass (need %lld)  %s\n",
                    c.expectation.figure.c_str(), static_cast<long long>(c.seeds_passed),
                    runs.size(), static_cast<long long>(c.seeds_needed),
                    c.passed ? "pass" : "FAIL");
      else
        std::printf("expect    %-24s mean %12s  %s\n", c.expectation.figure.c_str(),
                    fig(c.mean).c_str(), c.passed ? "pass" : "FAIL");
    }
    std::printf("result    %s -> %s\n", passed ? "PASSED" : "FAILED", out_dir.c_str());
  }
  return passed ? host::kExitPassed : host::kExitExpectationFailed;
}

// The scenario and options of a checkpointed run in DIR (--resume DIR).
void resume_invocation(const std::string& dir, std::string& scenario_path,
                       std::vector<host::Override>& overrides, host::RunOptions& options,
                       bool& isolate) {
  const host::RunInvocation inv = host::read_invocation(dir);
  if (!std::filesystem::exists(inv.scenario_path))
    throw host::UsageError("--resume " + dir + ": the run's scenario '" + inv.scenario_path +
                           "' is not there any more");
  if (host::read_file(inv.scenario_path) != inv.scenario_text)
    throw host::UsageError("--resume " + dir + ": the scenario '" + inv.scenario_path +
                           "' has changed since the run started; a changed scenario is a new run");
  scenario_path = inv.scenario_path;
  for (const auto& [key, value] : inv.overrides) overrides.push_back({key, value});
  if (!inv.agent_override.empty()) options.agent_override = inv.agent_override;
  options.checkpoint_every = inv.checkpoint_every;
  options.render_episodes = static_cast<int>(inv.render_episodes);
  options.resume = true;
  isolate = isolate || inv.isolate;
}

// Records how a checkpointed run started, so that --resume can go on with it.
void record_invocation(const std::string& out_dir, const std::string& scenario_path,
                       const std::vector<host::Override>& overrides,
                       const host::RunOptions& options, bool isolate) {
  host::RunInvocation inv;
  inv.scenario_path = std::filesystem::absolute(scenario_path).string();
  inv.scenario_text = host::read_file(scenario_path);
  for (const auto& o : overrides) inv.overrides.emplace_back(o.key, o.value);
  inv.agent_override = options.agent_override.value_or("");
  inv.checkpoint_every = options.checkpoint_every;
  inv.render_episodes = options.render_episodes;
  inv.isolate = isolate;
  host::write_invocation(out_dir, inv);
}

}  // namespace

int cmd_run(Args& args, const Globals& globals) {
  std::string scenario_path, out_dir, resume_dir;
  std::vector<host::Override> overrides;
  host::RunOptions options;
  bool quiet = false, fresh_options = false, isolate = false, check = false;
  while (!args.done()) {
    if (auto v = args.option("--out")) {
      out_dir = *v;
      fresh_options = true;
    } else if (auto v = args.option("--seed")) {
      overrides.push_back({"train.seed", std::to_string(parse_count("--seed", *v))});
    } else if (auto v = args.option("--seeds")) {
      const uint64_t n = parse_count("--seeds", *v);
      if (n == 0) throw host::UsageError("--seeds needs at least 1");
      std::string list = "[";
      for (uint64_t i = 1; i <= n; ++i) list += (i > 1 ? ", " : "") + std::to_string(i);
      overrides.push_back({"train.seeds", list + "]"});
    } else if (auto v = args.option("--set")) {
      overrides.push_back(host::parse_override(*v));
    } else if (auto v = args.option("--agent")) {
      options.agent_override = *v;
    } else if (args.flag("--render")) {
      options.render_episodes = 1;
    } else if (auto v = args.option("--render")) {
      options.render_episodes = static_cast<int>(parse_count("--render", *v));
    } else if (auto v = args.option("--checkpoint-every")) {
      options.checkpoint_every = static_cast<int64_t>(parse_count("--checkpoint-every", *v));
      if (options.checkpoint_every == 0)
        throw host::UsageError("--checkpoint-every needs at least 1 step");
    } else if (auto v = args.option("--resume")) {
      resume_dir = *v;
    } else if (auto v = args.option("--halt-after")) {
      options.halt_after = static_cast<int64_t>(parse_count("--halt-after", *v));
    } else if (args.flag("--check-only")) {
      check = true;
    } else if (args.flag("--isolate")) {
      isolate = true;
    } else if (args.flag("--help") || args.flag("-h")) {
      std::fputs(kRunHelp, stdout);
      return host::kExitPassed;
    } else if (args.flag("--quiet") || args.flag("-q")) {
      quiet = true;
    } else if (args.peek().rfind("-", 0) == 0) {
      throw host::UsageError(
          "run: unknown option '" + args.peek() +
          "' (--out, --seed, --seeds, --set, --agent, --isolate, --render, --checkpoint-every, "
          "--resume, --halt-after, --check-only, --quiet)");
    } else if (scenario_path.empty()) {
      scenario_path = args.next();
    } else {
      throw host::UsageError("run takes one scenario file; also got '" + args.peek() + "'");
    }
  }
  if (!resume_dir.empty()) {
    if (!scenario_path.empty() || fresh_options || !overrides.empty() || options.agent_override ||
        options.render_episodes != 0 || options.checkpoint_every != 0 || check)
      throw host::UsageError(
          "--resume DIR continues the run in DIR as it was started (see "
          "DIR/run.json); give only --halt-after and --quiet beside it");
    resume_invocation(resume_dir, scenario_path, overrides, options, isolate);
    out_dir = resume_dir;
  }
  if (scenario_path.empty())
    throw host::UsageError("run needs a scenario file: rlhost run SCENARIO.toml");

  const host::Scenario scenario = host::load_scenario(scenario_path, overrides);
  options.progress = !quiet && ::isatty(STDERR_FILENO);
  host::Registry registry(globals.plugin_path);
  if (isolate || scenario.isolate_agent)
    options.agent_source = std::make_shared<isolation::IsolatedAgents>(registry.search_path(),
                                                                       isolation::run_limits());
  if (check) return check_only(scenario, registry, options, quiet);
  if (out_dir.empty())
    out_dir = "runs/" + scenario.name + "-" +
              (scenario.seeds.empty() ? std::to_string(scenario.seed) : std::string("seeds"));
  if (options.checkpoint_every > 0 && !options.resume)
    record_invocation(out_dir, scenario_path, overrides, options, isolate);
  options.stream_episodes = true;
  host::install_interrupt_handlers();
  try {
    if (!scenario.seeds.empty()) return run_seeds(scenario, registry, options, out_dir, quiet);
    return run_one(scenario, registry, options, out_dir, quiet);
  } catch (const host::Halted& h) {
    std::fprintf(stderr, "rlhost: %s; continue with: rlhost run --resume %s\n", h.what(),
                 out_dir.c_str());
    return host::kExitHalted;
  }
}

}  // namespace rl::cli
