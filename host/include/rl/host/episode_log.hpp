// rl/host/episode_log.hpp — episodes.csv: one line per episode, written as
// the run goes, so that `tail -f` shows a run while it happens and a run that
// stops early keeps every episode it finished.
//
// Columns, fixed when the run starts (README "Watching runs"):
//   phase, episode, total_steps, wall_seconds, return, steps, ended,
//   then each environment episode metric under its own name,
//   then each agent training metric as agent.<name>.
// `steps` is the episode's length, `total_steps` the steps of its phase so
// far (this episode's included), `wall_seconds` the time since the run
// started, `ended` one of terminated, truncated, limit (the scenario's
// max_steps_per_episode) or budget (cut by train.steps). Numbers are written
// as the shortest text that reads back as the same double, wall_seconds to
// the microsecond.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <rl/host/episodes.hpp>
#include <string>
#include <vector>

namespace rl::host {

// "terminated", "truncated", "limit", "budget" for an rl_episode_end_t.
const char* episode_end_name(uint32_t end);

// The header line (with its '\n').
std::string episodes_csv_header(const std::vector<std::string>& env_metrics,
                                const std::vector<std::string>& agent_metrics);
// Appends the episode's line (with its '\n') to `out`.
void append_episode_line(std::string& out, const EpisodeRecord& episode);

// DIR/episodes.csv, appended to as episodes end. The lines reach the file at
// an episode's end once kFlushInterval has passed since they last did, and on
// flush() and destruction (a run that stops or fails flushes before it
// writes its summary).
class EpisodeLog {
 public:
  static constexpr std::chrono::milliseconds kFlushInterval{100};

  // Creates `dir`, writes `header` to DIR/episodes.csv (replacing the file),
  // then the lines of `earlier` (the episodes a resumed run already had).
  // Throws UsageError naming the file when it cannot be written.
  EpisodeLog(const std::string& dir, const std::string& header,
             const std::vector<EpisodeRecord>& earlier);
  ~EpisodeLog();
  EpisodeLog(const EpisodeLog&) = delete;
  EpisodeLog& operator=(const EpisodeLog&) = delete;

  void append(const EpisodeRecord& episode, std::chrono::steady_clock::time_point now);
  void flush();
  const std::string& path() const { return path_; }

 private:
  void write_out();
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string pending_;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace rl::host
