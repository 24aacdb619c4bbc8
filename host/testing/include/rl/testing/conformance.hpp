// rl/testing/conformance.hpp — the checks of `rlhost check FILE.so` in a
// Catch2 (v2) suite: each line of the report is a section.
//
//   TEST_CASE("my plugin conforms") { rl::testing::check_conformance("build/libmy_env.so"); }
#pragma once

#include <rl/host/check.hpp>
#include <string>

namespace rl::testing {

// The report of `rlhost check PATH` (docs/check.md): every check of every
// plugin in the library, run in a child process as rlhost check runs them,
// so that a plugin that crashes, or runs past `timeout_seconds` (0: no
// limit), gives a FAIL line naming the check it was in instead of ending the
// test program. Never throws for a misbehaving plugin.
rl::host::check::Report conformance_report(const std::string& path,
                                           const rl::host::check::Options& options = {},
                                           unsigned timeout_seconds = 300);

// Inside a TEST_CASE: one Catch2 section per line of conformance_report,
// named "<scope>: <check>" ("gridworld: env.reset_same_seed"). A FAIL line
// fails its section with the line as the message; PASS and SKIP lines pass,
// the line (a SKIP's reason) kept as the section's message. The report is
// computed once per library and options, not once per section.
void check_conformance(const std::string& path, const rl::host::check::Options& options = {},
                       unsigned timeout_seconds = 300);

// Registers a test case "conformance: <file name>" (tags "[conformance]")
// that calls check_conformance(path, options). Call it before Catch2's
// session starts. Returns true.
bool register_conformance(const std::string& path, const rl::host::check::Options& options = {});

}  // namespace rl::testing
