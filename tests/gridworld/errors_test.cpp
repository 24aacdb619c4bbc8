// Bad layouts and parameter values: each error names the parameter, where
// it went wrong, and what is allowed.
#include <catch2/catch.hpp>

#include "test_support.hpp"

using namespace rl::gridworld;
using Catch::Matchers::Contains;

namespace {

GridWorld with_layout(std::vector<std::string> rows) {
  Config c = preset("lecture3x3");
  c.layout = std::move(rows);
  return GridWorld(c);
}

}  // namespace

TEST_CASE("errors: a layout that is not rectangular names the row and its length") {
  REQUIRE_THROWS_WITH(with_layout({"S..", ".X", "X.G"}),
                      Contains("'layout'") && Contains("not rectangular") && Contains("row 1") &&
                          Contains("has 2 characters, row 0 has 3"));
}

TEST_CASE("errors: an unknown character names its row, column and the allowed ones") {
  REQUIRE_THROWS_WITH(with_layout({"S..", ".XZ", "X.G"}),
                      Contains("'Z'") && Contains("row 1, column 2") && Contains("S (start)") &&
                          Contains("# (wall)"));
  REQUIRE_THROWS_WITH(with_layout({"S..", ". .", "X.G"}),
                      Contains("' '") && Contains("row 1, column 1"));
}

TEST_CASE("errors: exactly one start and at least one target") {
  REQUIRE_THROWS_WITH(with_layout({"...", ".X.", "X.G"}), Contains("no start 'S'"));
  REQUIRE_THROWS_WITH(with_layout({"S..", ".S.", "X.G"}), Contains("second start") &&
                                                              Contains("row 1, column 1") &&
                                                              Contains("row 0, column 0"));
  REQUIRE_THROWS_WITH(with_layout({"S..", ".X.", "X.."}), Contains("no target 'G'"));
  CHECK_NOTHROW(with_layout({"S.G", ".X.", "G.G"}));  // several targets are fine
}

TEST_CASE("errors: an empty layout or an empty row") {
  REQUIRE_THROWS_WITH(with_layout({}), Contains("'layout' is empty"));
  REQUIRE_THROWS_WITH(with_layout({""}), Contains("row 0 is empty"));
}

TEST_CASE("errors: the errors are invalid_argument statuses") {
  try {
    with_layout({"S.Q", "..G"});
    FAIL("no exception");
  } catch (const rl::sdk::Error& e) {
    CHECK(e.status() == RL_STATUS_INVALID_ARGUMENT);
  }
}

TEST_CASE("errors: parameter values the C++ class receives directly are checked too") {
  Config c = preset("lecture3x3");
  c.actions = 3;
  REQUIRE_THROWS_WITH(GridWorld(c), Contains("'actions' = 3") && Contains("4") && Contains("5"));
  c = preset("lecture3x3");
  c.slip = 1.5;
  REQUIRE_THROWS_WITH(GridWorld(c), Contains("'slip'") && Contains("[0, 1]"));
  c = preset("lecture3x3");
  c.reward_step = NAN;
  REQUIRE_THROWS_WITH(GridWorld(c), Contains("'reward_step'") && Contains("finite"));
  REQUIRE_THROWS_WITH(preset("frozenlake5x5"), Contains("'preset'") && Contains("frozenlake5x5") &&
                                                   Contains("cliffwalking"));
  gridworld_test::ParamList trap;
  trap.string("trap", "explode");
  REQUIRE_THROWS_WITH(Parameters::schema.read(trap.params(), "gridworld"),
                      Contains("'trap'") && Contains("explode") && Contains("restart"));
}

TEST_CASE("errors: place() refuses walls and terminal cells") {
  Config c = preset("lecture3x3");
  c.layout = {"S#", "XG"};
  c.trap = TrapMode::Terminal;
  GridWorld env(c);
  env.reset(1);
  for (uint32_t s : {1u, 2u, 3u, 4u})
    REQUIRE_THROWS_WITH(env.place(s), Contains("state " + std::to_string(s)));
  CHECK_NOTHROW(env.place(0));
}
