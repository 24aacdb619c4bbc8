// One Catch2 test case per scenario file: run it and check [expect].
//
// Test cases are registered at start-up from the files found under
// scenarios/ (scenarios/full/ holds full-budget runs and is skipped), so a
// new scenario file is a new test without touching this file. The
// registration is rl::testing's (host/testing/), which suites outside this
// tree use the same way against an installed rlhost.
#include <rl/testing/scenarios.hpp>

namespace {

rl::testing::RegisterOptions options() {
  rl::testing::RegisterOptions o;
  o.plugin_path = {RL_PLUGIN_DIR};
  return o;
}

}  // namespace

RL_TESTING_SCENARIOS(RL_SOURCE_DIR "/scenarios", options());
