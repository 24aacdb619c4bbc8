// rlhost run --jobs, rlhost sweep and rlhost aggregate through the
// executable, on a small FrozenLake Q-learning scenario (300 training
// episodes per run: each run takes milliseconds).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <support/csv.hpp>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const char* const kScenario = R"(name = "sweep-test"
[env]
plugin = "gridworld"
[env.params]
preset = "frozenlake4x4"
[agent]
plugin = "q_learning"
[agent.params]
gamma = 0.99
alpha = 0.1
epsilon = 0.2
[train]
episodes = 300
max_steps_per_episode = 100
seed = 1
[eval]
episodes = 100
max_steps_per_episode = 100
[expect]
"eval.success_rate" = { min = 0.0 }
)";

std::string scenario_in(const std::string& dir, const std::string& extra = "") {
  const std::string path = dir + "/scenario.toml";
  write_text(path, kScenario + extra);
  return path;
}

// summary.json without the lines that hold times.
std::string without_times(const std::string& file) {
  std::istringstream in(read_text(file));
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("seconds") == std::string::npos && line.find("per_second") == std::string::npos)
      out += line + "\n";
  return out;
}

// Every file under `a` equals the one under `b` (summary.json apart from times).
void check_same_folders(const std::string& a, const std::string& b) {
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const auto rel = fs::relative(e.path(), a).string();
    INFO(rel);
    REQUIRE(fs::exists(b + "/" + rel));
    if (e.path().filename() == "summary.json")
      CHECK(without_times(e.path().string()) == without_times(b + "/" + rel));
    else if (e.path().filename() == "episodes.csv")
      CHECK(rl::test::episodes_without_times(read_text(e.path().string())) ==
            rl::test::episodes_without_times(read_text(b + "/" + rel)));
    else
      CHECK(read_text(e.path().string()) == read_text(b + "/" + rel));
    ++files;
  }
  size_t other = 0;
  for (const auto& e : fs::recursive_directory_iterator(b)) other += e.is_regular_file() ? 1 : 0;
  CHECK(files == other);
}

json read_json(const std::string& path) { return json::parse(read_text(path)); }

// The CSV's rows, split at commas (the test's values hold none).
std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) row.push_back(cell);
    if (!line.empty() && line.back() == ',') row.push_back("");
    rows.push_back(row);
  }
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  FAIL("no column " << name);
  return 0;
}

}  // namespace

TEST_CASE("sweep: run --seeds 3 --jobs 2 writes what --jobs 1 writes", "[sweep]") {
  const std::string dir = temp_dir("jobs");
  const std::string file = scenario_in(dir);
  const Outcome one = rlhost("run " + file + " --seeds 3 --jobs 1 --out " + dir + "/one");
  INFO(one.output);
  REQUIRE(one.exit_status == 0);
  const Outcome two = rlhost("run " + file + " --seeds 3 --jobs 2 --out " + dir + "/two");
  INFO(two.output);
  REQUIRE(two.exit_status == 0);
  for (const char* f : {"seed-1/episodes.csv", "seed-3/values.csv", "seed-2/scenario.toml"})
    REQUIRE(fs::exists(dir + "/two/" + f));
  check_same_folders(dir + "/one", dir + "/two");
  // The multi-seed summary has no times: byte for byte the same.
  CHECK(read_text(dir + "/one/summary.json") == read_text(dir + "/two/summary.json"));
  const json s = read_json(dir + "/two/summary.json");
  const json& f = s["figures"]["eval.mean_return"];
  CHECK(f["per_seed"].size() == 3);
  CHECK(f["ci95"][0].get<double>() <= f["mean"].get<double>());
  CHECK(f["mean"].get<double>() <= f["ci95"][1].get<double>());
  CHECK(f.contains("iqm"));
  CHECK(two.output.find("95% bootstrap interval") != std::string::npos);
}

TEST_CASE("sweep: a failing seed in a child process fails the run with its message", "[sweep]") {
  const std::string dir = temp_dir("jobs_fail");
  const std::string file = scenario_in(dir);
  // A figure no run has: each child refuses it before training.
  const Outcome r = rlhost(
      "run " + file + " --seeds 2 --jobs 2 --set 'expect.\"eval.metrics.nope\"={min=0}' --out " +
      dir + "/out");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK(r.output.find("reports no episode metric 'nope'") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/out/summary.json"));
}

TEST_CASE("sweep: a 2x2 sweep over 3 seeds writes the table with intervals", "[sweep]") {
  const std::string dir = temp_dir("sweep2x2");
  const std::string file = scenario_in(dir);
  const Outcome r = rlhost("sweep " + file +
                           " --grid agent.params.alpha=0.05,0.5 --grid agent.params.gamma=0.9,0.99"
                           " --seeds 3 --jobs 2 --metric eval.mean_return --out " +
                           dir + "/out");
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  const auto rows = read_csv(dir + "/out/sweep.csv");
  REQUIRE(rows.size() == 5);  // header and four cells
  const auto& h = rows[0];
  const size_t alpha = column(h, "agent.params.alpha"), gamma = column(h, "agent.params.gamma");
  const size_t mean = column(h, "eval.mean_return.mean"), best = column(h, "best");
  const size_t low = column(h, "eval.mean_return.ci95_low");
  const size_t high = column(h, "eval.mean_return.ci95_high");
  const size_t iqm = column(h, "eval.mean_return.iqm");
  const std::vector<std::pair<std::string, std::string>> grid = {
      {"0.05", "0.9"}, {"0.05", "0.99"}, {"0.5", "0.9"}, {"0.5", "0.99"}};
  int bests = 0;
  double best_mean = -1e300, top = -1e300;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    REQUIRE(row.size() == h.size());
    INFO("row " << i);
    CHECK(row[alpha] == grid[i - 1].first);
    CHECK(row[gamma] == grid[i - 1].second);
    // The cell's figures are those of its three seed folders.
    std::vector<double> returns;
    for (int seed = 1; seed <= 3; ++seed) {
      const std::string seed_dir = dir + "/out/" + row[0] + "/seed-" + std::to_string(seed);
      const json s = read_json(seed_dir + "/summary.json");
      CHECK(s["agent_params"]["alpha"].get<double>() == std::stod(row[alpha]));
      CHECK(s["agent_params"]["gamma"].get<double>() == std::stod(row[gamma]));
      returns.push_back(s["eval"]["mean_return"].get<double>());
    }
    const double m = (returns[0] + returns[1] + returns[2]) / 3;
    CHECK(std::stod(row[mean]) == Approx(m));
    const double lo = std::stod(row[low]), hi = std::stod(row[high]);
    CHECK(lo <= m);
    CHECK(m <= hi);
    CHECK(lo >= *std::min_element(returns.begin(), returns.end()));
    CHECK(hi <= *std::max_element(returns.begin(), returns.end()));
    CHECK(std::stod(row[iqm]) == Approx(m));  // three seeds: nothing trimmed
    if (row[best] == "true") {
      ++bests;
      best_mean = m;
    }
    top = std::max(top, m);
    CHECK(fs::exists(dir + "/out/" + row[0] + "/summary.json"));
  }
  CHECK(bests == 1);
  CHECK(best_mean == top);
  const std::string md = read_text(dir + "/out/sweep.md");
  CHECK(md.find("| cell | agent.params.alpha | agent.params.gamma | best |") != std::string::npos);
  CHECK(md.find("**best**") != std::string::npos);
  CHECK(md.find("95% bootstrap confidence interval") != std::string::npos);
  CHECK(md.find("| cell-4 | 0.5 | 0.99 |") != std::string::npos);

  SECTION("a cell's run is the run with its values set") {
    const Outcome one = rlhost("run " + file +
                               " --set agent.params.alpha=0.5 --set agent.params.gamma=0.9"
                               " --seed 2 --quiet --out " +
                               dir + "/direct");
    REQUIRE(one.exit_status == 0);
    check_same_folders(dir + "/direct", dir + "/out/cell-3/seed-2");
  }
}

TEST_CASE("sweep: a sweep table in the scenario, checked like the other keys", "[sweep]") {
  const std::string dir = temp_dir("sweep_table");
  SECTION("the grid of the table") {
    const std::string file = scenario_in(dir, R"(
[sweep]
metric = "eval.success_rate"
[sweep.grid]
"agent.params.epsilon" = [0.1, 0.3]
)");
    const Outcome r = rlhost("sweep " + file + " --quiet --out " + dir + "/out");
    INFO(r.output);
    REQUIRE(r.exit_status == 0);
    const auto rows = read_csv(dir + "/out/sweep.csv");
    REQUIRE(rows.size() == 3);
    CHECK(rows[1][column(rows[0], "agent.params.epsilon")] == "0.1");
    CHECK(rows[1][column(rows[0], "seeds")] == "1");
    CHECK(read_text(dir + "/out/sweep.md")
              .find("highest mean of eval.success_rate ([sweep] metric)") != std::string::npos);
    // rlhost run ignores the table.
    CHECK(rlhost("run " + file + " --quiet --out " + dir + "/run").exit_status == 0);
  }
  SECTION("an entry that is not a list") {
    const std::string file = scenario_in(dir, "[sweep.grid]\n\"agent.params.alpha\" = 0.1\n");
    const Outcome r = rlhost("sweep " + file + " --out " + dir + "/out");
    CHECK(r.exit_status == 2);
    CHECK(r.output.find("scenario.toml:22:") != std::string::npos);
    CHECK(r.output.find("must be a non-empty list") != std::string::npos);
  }
  SECTION("an unknown key") {
    const std::string file = scenario_in(dir, "[sweep]\nmetrik = \"eval.mean_return\"\n");
    const Outcome r =
        rlhost("sweep " + file + " --grid agent.params.alpha=0.1 --out " + dir + "/out");
    CHECK(r.exit_status == 2);
    CHECK(r.output.find("scenario.toml:22:1: unknown key 'metrik' in [sweep]") !=
          std::string::npos);
  }
  SECTION("a value the plugin refuses: nothing runs") {
    const std::string file = scenario_in(dir);
    const Outcome r =
        rlhost("sweep " + file + " --grid agent.params.alpha=0.1,7 --out " + dir + "/out");
    INFO(r.output);
    CHECK(r.exit_status == 2);
    CHECK(r.output.find("sweep cell-2 (agent.params.alpha=7)") != std::string::npos);
    CHECK_FALSE(fs::exists(dir + "/out"));
  }
}

TEST_CASE("sweep: aggregate over separately run seeds equals --seeds", "[sweep]") {
  const std::string dir = temp_dir("aggregate");
  const std::string file = scenario_in(dir);
  REQUIRE(rlhost("run " + file + " --seeds 3 --quiet --out " + dir + "/seeds").exit_status == 0);
  for (int s = 1; s <= 3; ++s)
    REQUIRE(rlhost("run " + file + " --seed " + std::to_string(s) + " --quiet --out " + dir +
                   "/job-" + std::to_string(s))
                .exit_status == 0);
  const Outcome r = rlhost("aggregate " + dir + "/job-1 " + dir + "/job-2 " + dir +
                           "/job-3 --out " + dir + "/agg");
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  json a = read_json(dir + "/agg/summary.json"), b = read_json(dir + "/seeds/summary.json");
  CHECK(a["runs"] == json({"../job-1", "../job-2", "../job-3"}));
  a.erase("runs");
  b.erase("runs");
  CHECK(a.dump(2) == b.dump(2));
  CHECK(fs::exists(dir + "/agg/sweep.md"));
  CHECK(read_csv(dir + "/agg/sweep.csv").size() == 2);
  // A multi-seed folder stands for its seed folders.
  const Outcome again = rlhost("aggregate " + dir + "/seeds --quiet --out " + dir + "/agg2");
  REQUIRE(again.exit_status == 0);
  json c = read_json(dir + "/agg2/summary.json");
  CHECK(c["runs"] == json({"../seeds/seed-1", "../seeds/seed-2", "../seeds/seed-3"}));
  c.erase("runs");
  CHECK(c.dump(2) == b.dump(2));

  SECTION("refuses runs of another scenario, naming the key") {
    REQUIRE(rlhost("run " + file + " --seed 4 --set agent.params.alpha=0.2 --quiet --out " + dir +
                   "/other")
                .exit_status == 0);
    const Outcome bad =
        rlhost("aggregate " + dir + "/job-1 " + dir + "/other --out " + dir + "/bad");
    CHECK(bad.exit_status == 2);
    CHECK(bad.output.find("agent.params.alpha is 0.1 in the first and 0.2 in the second") !=
          std::string::npos);
    CHECK_FALSE(fs::exists(dir + "/bad"));
  }
  SECTION("refuses a seed twice") {
    const Outcome bad =
        rlhost("aggregate " + dir + "/job-1 " + dir + "/seeds --out " + dir + "/bad");
    CHECK(bad.exit_status == 2);
    CHECK(bad.output.find("seed 1 is there twice") != std::string::npos);
  }
  SECTION("refuses a folder that is not a finished run") {
    const Outcome bad = rlhost("aggregate " + dir + " --out " + dir + "/bad");
    CHECK(bad.exit_status == 2);
    CHECK(bad.output.find("no summary.json") != std::string::npos);
  }
}

TEST_CASE("sweep: --set KEY=none removes a key", "[sweep]") {
  const std::string dir = temp_dir("set_none");
  const std::string file = scenario_in(dir);
  const Outcome both =
      rlhost("run " + file + " --set train.steps=2000 --quiet --out " + dir + "/a");
  CHECK(both.exit_status == 2);
  CHECK(both.output.find("give either train.episodes or train.steps") != std::string::npos);
  const Outcome steps =
      rlhost("run " + file + " --set train.episodes=none --set train.steps=2000 --quiet --out " +
             dir + "/b");
  INFO(steps.output);
  REQUIRE(steps.exit_status == 0);
  const json s = read_json(dir + "/b/summary.json");
  CHECK(s["train"]["steps"].get<int64_t>() >= 2000);
  CHECK(read_text(dir + "/b/scenario.toml").find("episodes = 300") == std::string::npos);
  const Outcome typo =
      rlhost("run " + file + " --set train.episode=none --quiet --out " + dir + "/c");
  CHECK(typo.exit_status == 2);
  CHECK(typo.output.find("no 'episode' in [train] (did you mean 'episodes'?)") !=
        std::string::npos);
}
