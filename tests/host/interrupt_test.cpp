// A run stopped by SIGINT or SIGTERM after it started keeps its work: a
// readable episodes.csv with every finished episode (the same lines as an
// uninterrupted run's first ones, apart from times) and a summary.json with
// "status": "interrupted"; rlhost exits 128 + the signal's number.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../support/csv.hpp"
#include "run_helpers.hpp"

namespace {

const std::string kScenario =
    std::string(RL_SOURCE_DIR) + "/scenarios/tabular/frozenlake4x4-q-learning.toml";
// Far more than runs in the time the test waits: the signal comes first.
const std::string kLong = " --set train.episodes=50000000 --set eval.episodes=100 --quiet";

size_t lines(const std::string& text) {
  size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, by)) out.push_back(item);
  return out;
}

// Starts `rlhost run` into `out`, waits until episodes.csv has more than
// `min_lines` lines, sends `signal`, returns the exit status.
int interrupted_run(const std::string& out, int signal, size_t min_lines) {
  const std::string command = "exec " + std::string(RL_HOST_EXE) + " run " + kScenario + kLong +
                              " --out " + out + " >" + out + ".txt 2>&1";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines(read_text(out + "/episodes.csv")) <= min_lines &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("run: SIGINT stops at an episode boundary, keeps every finished episode, exits 130") {
  const auto dir = temp_dir("interrupt_sigint");
  const std::string out = dir + "/out";
  const int status = interrupted_run(out, SIGINT, 2000);
  INFO(read_text(out + ".txt"));
  REQUIRE(status == 130);
  CHECK_THAT(read_text(out + ".txt"), Catch::Contains("run stopped: interrupted by SIGINT"));

  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  CHECK(summary["status"] == "interrupted");
  CHECK_THAT(summary["reason"].get<std::string>(), Catch::Contains("SIGINT"));
  CHECK(summary["passed"] == false);
  const int64_t episodes = summary["train"]["episodes"].get<int64_t>();
  CHECK(episodes > 2000);
  CHECK(summary["eval"]["episodes"] == 0);

  // Every finished episode, each line whole, numbered 0, 1, 2, ...
  const std::string csv = read_text(out + "/episodes.csv");
  const auto rows = split(csv, '\n');
  REQUIRE(static_cast<int64_t>(rows.size()) == episodes + 1);
  const size_t columns = split(rows[0], ',').size();
  for (int64_t k = 0; k < episodes; ++k) {
    const auto fields = split(rows[static_cast<size_t>(k) + 1], ',');
    REQUIRE(fields.size() == columns);
    REQUIRE(fields[0] == "train");
    REQUIRE(fields[1] == std::to_string(k));
  }
  // The same episodes as a run with that budget, apart from the times.
  const std::string whole = dir + "/whole";
  const auto r = rlhost("run " + kScenario + " --set train.episodes=" + std::to_string(episodes) +
                        " --set eval.episodes=0 --set 'expect.\"eval.success_rate\"=none'"
                        " --quiet --out " +
                        whole);
  INFO(r.output);
  REQUIRE(r.exit_status <= 1);
  CHECK(rl::test::episodes_without_times(csv) ==
        rl::test::episodes_without_times(read_text(whole + "/episodes.csv")));
}

TEST_CASE("run: SIGTERM stops the run as SIGINT does, exit 143") {
  const auto dir = temp_dir("interrupt_sigterm");
  const std::string out = dir + "/out";
  const int status = interrupted_run(out, SIGTERM, 500);
  INFO(read_text(out + ".txt"));
  REQUIRE(status == 143);
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  CHECK(summary["status"] == "interrupted");
  CHECK_THAT(summary["reason"].get<std::string>(), Catch::Contains("SIGTERM"));
  const auto rows = split(read_text(out + "/episodes.csv"), '\n');
  CHECK(static_cast<int64_t>(rows.size()) == summary["train"]["episodes"].get<int64_t>() + 1);
}

TEST_CASE("run: a completed run's summary says so, its numbers are numbers") {
  const auto dir = temp_dir("completed_status");
  const auto r = rlhost("run " + kScenario +
                        " --set train.episodes=200 --set eval.episodes=10 --quiet --out " + dir);
  REQUIRE(r.exit_status <= 1);
  const auto summary = nlohmann::json::parse(read_text(dir + "/summary.json"));
  CHECK(summary["status"] == "completed");
  CHECK_FALSE(summary.contains("reason"));
  for (const char* phase : {"train", "eval"})
    for (const auto& [key, value] : summary[phase].items()) {
      INFO(phase << "." << key);
      CHECK((value.is_number() || value.is_object() || value.is_null()));
    }
  // The header names every column, agent metrics as agent.<name>.
  const std::string csv = read_text(dir + "/episodes.csv");
  CHECK(csv.rfind("phase,episode,total_steps,wall_seconds,return,steps,ended,success,trap_visits,"
                  "boundary_hits,agent.epsilon,",
                  0) == 0);
  CHECK(lines(csv) == 1 + 200 + 10);
}
