// `rlhost check` (the conformance checker) on the two bandit libraries.
#include <catch2/catch.hpp>
#include <rl/host/check.hpp>
#include <support/plugins.hpp>

namespace {

void conforms(const std::string& file) {
  const auto report = rl::host::check::check_library(rl::test::plugin_file(file));
  for (const auto& line : report.lines()) {
    INFO(rl::host::check::Report::format(line));
    CHECK(line.verdict != rl::host::check::Verdict::Fail);
  }
  CHECK(report.passed());
  CHECK(report.count(rl::host::check::Verdict::Pass) > 20);
}

}  // namespace

TEST_CASE("bandit: rlhost check passes librl_bandit") { conforms("librl_bandit.so"); }
TEST_CASE("bandit: rlhost check passes librl_bandits") { conforms("librl_bandits.so"); }
