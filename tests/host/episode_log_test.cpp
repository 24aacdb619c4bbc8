// episodes.csv's lines: the columns in their order, numbers as the shortest
// text that reads back as the same double (as rl::sdk::format_number writes
// them), times to the microsecond.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <rl/host/episode_log.hpp>
#include <rl/sdk/format.hpp>

using rl::host::EpisodeRecord;

TEST_CASE("episodes.csv: header and line") {
  CHECK(rl::host::episodes_csv_header({"success"}, {"epsilon", "loss"}) ==
        "phase,episode,total_steps,wall_seconds,return,steps,ended,success,agent.epsilon,"
        "agent.loss\n");
  EpisodeRecord e{true, 3, 7, -1.5, {1.0}, RL_EPISODE_TERMINATED, 40, 0.25, {0.1, 2.0}};
  std::string line;
  rl::host::append_episode_line(line, e);
  CHECK(line == "train,3,40,0.250000,-1.5,7,terminated,1,0.1,2\n");
  e.training = false;
  e.end = RL_EPISODE_ABORTED;
  line.clear();
  rl::host::append_episode_line(line, e);
  CHECK(line.rfind("eval,3,40,0.250000,-1.5,7,budget,", 0) == 0);
  CHECK(std::string(rl::host::episode_end_name(RL_EPISODE_TRUNCATED)) == "truncated");
  CHECK(std::string(rl::host::episode_end_name(RL_EPISODE_TIME_LIMIT)) == "limit");
}

TEST_CASE("episodes.csv: every number as format_number writes it") {
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {0.0, -0.0, 1.0, -1.0, 12345.0, 99999.0, -99999.0, 100000.0, 1e6, 123456.0, 0.1,
                   1e-5, -132.40241245609494, 0.7412000000000001, 2.5, inf, -inf, std::nan("")}) {
    EpisodeRecord e{true, 0, 0, x, {x}, RL_EPISODE_TERMINATED, 0, 0.0, {}};
    std::string line;
    rl::host::append_episode_line(line, e);
    const std::string n = rl::sdk::format_number(x);
    INFO(n);
    CHECK(line == "train,0,0,0.000000," + n + ",0,terminated," + n + "\n");
  }
}
