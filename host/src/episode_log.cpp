#include <charconv>
#include <cmath>
#include <filesystem>
#include <rl/host/episode_log.hpp>
#include <rl/host/errors.hpp>
#include <rl/sdk/format.hpp>

namespace rl::host {

namespace {

void append_integer(std::string& out, int64_t x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

// The shortest text that reads back as x (rl::sdk::format_number).
void append_number(std::string& out, double x) {
  // Whole numbers below 10^5 (counts, flags, most rewards), the common case:
  // as integers, which is what to_chars gives them (from 10^5 on it may
  // prefer "1e+05"), only faster.
  if (x > -1e5 && x < 1e5 && x == static_cast<double>(static_cast<int64_t>(x)) &&
      !(x == 0 && std::signbit(x))) {
    append_integer(out, static_cast<int64_t>(x));
    return;
  }
  if (std::isnan(x)) {
    out += "nan";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

// Seconds to the microsecond ("0.000214", "12.345678").
void append_seconds(std::string& out, double x) {
  char buf[48];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, 6);
  out.append(buf, r.ptr);
}

}  // namespace

const char* episode_end_name(uint32_t end) {
  switch (end) {
    case RL_EPISODE_TERMINATED:
      return "terminated";
    case RL_EPISODE_TRUNCATED:
      return "truncated";
    case RL_EPISODE_TIME_LIMIT:
      return "limit";
    case RL_EPISODE_ABORTED:
      return "budget";
    default:
      return "unknown";
  }
}

std::string episodes_csv_header(const std::vector<std::string>& env_metrics,
                                const std::vector<std::string>& agent_metrics) {
  std::string out = "phase,episode,total_steps,wall_seconds,return,steps,ended";
  for (const auto& m : env_metrics) out += "," + m;
  for (const auto& m : agent_metrics) out += ",agent." + m;
  return out + "\n";
}

void append_episode_line(std::string& out, const EpisodeRecord& e) {
  out += e.training ? "train," : "eval,";
  append_integer(out, e.index);
  out += ',';
  append_integer(out, e.total_steps);
  out += ',';
  append_seconds(out, e.wall_seconds);
  out += ',';
  append_number(out, e.episode_return);
  out += ',';
  append_integer(out, e.steps);
  out += ',';
  out += episode_end_name(e.end);
  for (double m : e.metrics) {
    out += ',';
    append_number(out, m);
  }
  for (double m : e.agent_metrics) {
    out += ',';
    append_number(out, m);
  }
  out += '\n';
}

EpisodeLog::EpisodeLog(const std::string& dir, const std::string& header,
                       const std::vector<EpisodeRecord>& earlier)
    : path_((std::filesystem::path(dir) / "episodes.csv").string()),
      last_flush_(std::chrono::steady_clock::now()) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create the output folder '" + dir + "': " + ec.message());
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) throw UsageError("cannot write '" + path_ + "'");
  pending_ = header;
  for (const auto& e : earlier) append_episode_line(pending_, e);
  write_out();
}

EpisodeLog::~EpisodeLog() {
  if (file_ == nullptr) return;
  if (!pending_.empty()) std::fwrite(pending_.data(), 1, pending_.size(), file_);
  std::fclose(file_);
}

void EpisodeLog::append(const EpisodeRecord& e, std::chrono::steady_clock::time_point now) {
  append_episode_line(pending_, e);
  if (now - last_flush_ >= kFlushInterval) {
    last_flush_ = now;
    write_out();
  }
}

void EpisodeLog::flush() {
  last_flush_ = std::chrono::steady_clock::now();
  write_out();
}

void EpisodeLog::write_out() {
  const bool ok = std::fwrite(pending_.data(), 1, pending_.size(), file_) == pending_.size() &&
                  std::fflush(file_) == 0;
  pending_.clear();
  if (!ok) throw UsageError("cannot write '" + path_ + "'");
}

}  // namespace rl::host
