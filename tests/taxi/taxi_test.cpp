// Taxi-v3 against Gymnasium's TaxiEnv: the encoding, known transitions, the
// walls, pickups and drop-offs, the initial-state distribution, the ANSI
// text; value iteration's values against shortest paths; rlhost check.
#include <catch2/catch.hpp>
#include <deque>
#include <map>
#include <rl/host/calls.hpp>
#include <rl/host/check.hpp>
#include <support/episodes.hpp>

#include "taxi_env.hpp"

using namespace rl::taxi;

namespace {

struct Expected {
  uint32_t next;
  double reward;
  bool terminated;
};

void check_step(uint32_t state, uint32_t action, Expected e) {
  INFO("state " << state << ", action " << action);
  const Outcome& o = Taxi::dynamics().at(state, action);
  CHECK(o.next == e.next);
  CHECK(o.reward == e.reward);
  CHECK(o.terminated == e.terminated);
}

}  // namespace

TEST_CASE("taxi: the state encoding is Gymnasium's") {
  CHECK(encode(3, 1, 2, 0) == 328);  // Gymnasium's documented example
  for (uint32_t s = 0; s < kStates; ++s) {
    const Decoded d = decode(s);
    CHECK(encode(d.row, d.col, d.passenger, d.destination) == s);
  }
}

TEST_CASE("taxi: Gymnasium's transitions from state 328") {
  // env.P[328] of Gymnasium's Taxi: taxi (3, 1), passenger at Y, destination R.
  check_step(328, South, {428, -1, false});
  check_step(328, North, {228, -1, false});
  check_step(328, East, {348, -1, false});
  check_step(328, West, {328, -1, false});  // the wall "| |" west of (3, 1)
  check_step(328, Pickup, {328, -10, false});
  check_step(328, Dropoff, {328, -10, false});
}

TEST_CASE("taxi: the walls of the map, and the edges") {
  // East blocked from (0,1), (1,1), (3,0), (4,0), (3,2), (4,2); west from their neighbours.
  const uint32_t blocked[][2] = {{0, 1}, {1, 1}, {3, 0}, {4, 0}, {3, 2}, {4, 2}};
  for (const auto& b : blocked) {
    check_step(encode(b[0], b[1], 0, 1), East, {encode(b[0], b[1], 0, 1), -1, false});
    check_step(encode(b[0], b[1] + 1, 0, 1), West, {encode(b[0], b[1] + 1, 0, 1), -1, false});
  }
  check_step(encode(2, 1, 0, 1), East, {encode(2, 2, 0, 1), -1, false});  // row 2 is open
  check_step(encode(0, 2, 3, 1), North, {encode(0, 2, 3, 1), -1, false});
  check_step(encode(4, 2, 3, 1), South, {encode(4, 2, 3, 1), -1, false});
  check_step(encode(2, 4, 3, 1), East, {encode(2, 4, 3, 1), -1, false});
  check_step(encode(2, 0, 3, 1), West, {encode(2, 0, 3, 1), -1, false});
  // No walls between rows: south from (0, 1) under "R: |" goes down.
  check_step(encode(0, 3, 3, 1), South, {encode(1, 3, 3, 1), -1, false});
}

TEST_CASE("taxi: pickups and drop-offs as Gymnasium's rules") {
  // Pickup at the passenger's location: in the taxi, -1.
  check_step(encode(0, 0, 0, 1), Pickup, {encode(0, 0, 4, 1), -1, false});
  // Pickup elsewhere, or with the passenger already in: -10, nothing changes.
  check_step(encode(0, 1, 0, 1), Pickup, {encode(0, 1, 0, 1), -10, false});
  check_step(encode(0, 0, 4, 1), Pickup, {encode(0, 0, 4, 1), -10, false});
  // Drop-off at the destination: +20, the episode ends, the passenger is there.
  check_step(encode(0, 4, 4, 1), Dropoff, {encode(0, 4, 1, 1), 20, true});
  // At another of R, G, Y, B: the passenger gets out there, -1.
  check_step(encode(4, 0, 4, 1), Dropoff, {encode(4, 0, 2, 1), -1, false});
  // Anywhere else, or without the passenger: -10.
  check_step(encode(2, 2, 4, 1), Dropoff, {encode(2, 2, 4, 1), -10, false});
  check_step(encode(0, 4, 0, 1), Dropoff, {encode(0, 4, 0, 1), -10, false});
}

TEST_CASE(
    "taxi: episodes start uniformly in the 300 states with the passenger away from the "
    "destination") {
  std::map<uint32_t, int> count;
  Taxi env;
  const int n = 300 * 200;
  for (int k = 0; k < n; ++k) ++count[env.reset(static_cast<uint64_t>(k))];
  CHECK(count.size() == 300);
  double chi2 = 0;
  for (const auto& [s, c] : count) {
    const Decoded d = decode(s);
    CHECK(d.passenger < 4);
    CHECK(d.passenger != d.destination);
    chi2 += (c - 200.0) * (c - 200.0) / 200.0;
  }
  CHECK(chi2 < 402.0);  // the chi-square 0.9999 quantile for 299 degrees of freedom is about 401
}

TEST_CASE("taxi: the ANSI text is Gymnasium's, character for character") {
  Taxi env;
  env.place(328);
  const std::string expected =
      "+---------+\n"
      "|\x1b[35mR\x1b[0m: | : :G|\n"
      "| : | : : |\n"
      "| : : : : |\n"
      "| |\x1b[43m \x1b[0m: | : |\n"
      "|\x1b[34;1mY\x1b[0m| : |B: |\n"
      "+---------+\n"
      "\n";
  CHECK(env.render_ansi() == expected);
  env.step(North);  // to (2, 1)
  CHECK_THAT(env.render_ansi(), Catch::EndsWith("  (North)\n"));
  env.place(encode(0, 4, 4, 1));  // passenger in the taxi at G, destination G
  CHECK_THAT(env.render_ansi(), Catch::Contains(":\x1b[35m\x1b[42mG\x1b[0m\x1b[0m|\n"));
}

TEST_CASE("taxi: value iteration's values are the shortest-path optimum, 2379/300 on average") {
  // Independently: V*(s0) = 19 - d(taxi, passenger) - d(passenger, destination), d by BFS.
  auto distance = [](uint32_t r0, uint32_t c0, uint32_t r1, uint32_t c1) {
    std::deque<std::pair<uint32_t, uint32_t>> queue{{r0 * 5 + c0, 0}};
    std::vector<bool> seen(25, false);
    seen[r0 * 5 + c0] = true;
    while (!queue.empty()) {
      const auto [cell, d] = queue.front();
      queue.pop_front();
      if (cell == r1 * 5 + c1) return d;
      for (uint32_t a : {South, North, East, West}) {
        const Decoded to = decode(Taxi::dynamics().at(encode(cell / 5, cell % 5, 0, 1), a).next);
        const uint32_t next = to.row * 5 + to.col;
        if (!seen[next]) {
          seen[next] = true;
          queue.push_back({next, d + 1});
        }
      }
    }
    return 1000u;
  };
  rl::test::Session session(rl::test::Plugin("librl_taxi.so", "taxi"), "",
                            rl::test::Plugin("librl_dp.so", "value_iteration"), "gamma = 1.0", 1);
  session.episodes().evaluate(1, 200);
  const auto* ext = rl::host::find_extension<rl_agent_tabular_values_t>(*session.agent());
  REQUIRE(ext != nullptr);
  std::vector<double> v(kStates);
  rl_error_t err{};
  REQUIRE(ext->values(session.agent(), v.data(), v.size(), &err) == RL_STATUS_OK);
  double sum = 0;
  for (uint32_t s : Taxi::dynamics().initial_states()) {
    const Decoded d = decode(s);
    const auto& p = kLocs[d.passenger];
    const auto& g = kLocs[d.destination];
    const double optimum =
        19.0 - distance(d.row, d.col, p[0], p[1]) - distance(p[0], p[1], g[0], g[1]);
    INFO("state " << s);
    CHECK(v[s] == Approx(optimum).margin(1e-6));
    sum += v[s];
  }
  CHECK(sum / 300 == Approx(2379.0 / 300).margin(1e-6));
}

TEST_CASE("taxi: rlhost check passes librl_taxi") {
  const auto report = rl::host::check::check_library(rl::test::plugin_file("librl_taxi.so"));
  for (const auto& line : report.lines()) {
    INFO(rl::host::check::Report::format(line));
    CHECK(line.verdict == rl::host::check::Verdict::Pass);
  }
  CHECK(report.passed());
}
