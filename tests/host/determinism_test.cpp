// Same scenario and seed: identical episodes.csv and summary.json (apart
// from the wall-clock figures).
#include <catch2/catch.hpp>
#include <sstream>

#include "../support/csv.hpp"
#include "run_helpers.hpp"

namespace {

std::string without_times(const std::string& json) {
  std::istringstream in(json);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("wall_seconds") == std::string::npos &&
        line.find("steps_per_second") == std::string::npos)
      out += line + "\n";
  return out;
}

const std::string kSlippery = R"(name = "det"
[env]
plugin = "gridworld"
[env.params]
preset = "frozenlake4x4"
[agent]
plugin = "random"
[train]
episodes = 200
max_steps_per_episode = 100
seed = 7
[eval]
episodes = 50
)";

}  // namespace

TEST_CASE("same scenario and seed give identical results, another seed differs") {
  const auto dir = temp_dir("determinism");
  write_text(dir + "/s.toml", kSlippery);
  for (const char* run : {"a", "b"}) {
    const auto r = rlhost("run " + dir + "/s.toml --quiet --out " + dir + "/" + run);
    INFO(r.output);
    REQUIRE(r.exit_status == 0);
  }
  REQUIRE(rlhost("run " + dir + "/s.toml --quiet --seed 8 --out " + dir + "/c").exit_status == 0);
  const auto a = rl::test::episodes_without_times(read_text(dir + "/a/episodes.csv"));
  REQUIRE(a.size() > 1000);
  REQUIRE(a == rl::test::episodes_without_times(read_text(dir + "/b/episodes.csv")));
  REQUIRE(without_times(read_text(dir + "/a/summary.json")) ==
          without_times(read_text(dir + "/b/summary.json")));
  REQUIRE(a != rl::test::episodes_without_times(read_text(dir + "/c/episodes.csv")));
}
