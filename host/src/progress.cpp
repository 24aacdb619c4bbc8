#include "progress.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace rl::host {

Progress::Progress(bool enabled, std::string phase, int64_t total, bool by_steps)
    : enabled_(enabled && total > 0),
      phase_(std::move(phase)),
      total_(total),
      by_steps_(by_steps),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(int64_t episodes, int64_t steps, double recent) {
  if (!enabled_) return;
  episodes_ = episodes;
  steps_ = steps;
  recent_ = recent;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  draw(episodes, steps, recent);
}

namespace {

// "mm:ss", or "h:mm:ss" from an hour on, as tqdm writes times.
std::string clock_text(double seconds) {
  const auto t = static_cast<long long>(seconds + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%02lld:%02lld", t / 60, t % 60);
  return buf;
}

// A rate with a unit prefix: "950", "43.8k", "2.31M".
std::string rate_text(double x) {
  char buf[32];
  if (x >= 1e6)
    std::snprintf(buf, sizeof buf, "%.3gM", x / 1e6);
  else if (x >= 1e3)
    std::snprintf(buf, sizeof buf, "%.3gk", x / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

void Progress::draw(int64_t episodes, int64_t steps, double recent) {
  const int64_t done_units = by_steps_ ? steps : episodes;
  const double done = static_cast<double>(done_units) / static_cast<double>(total_);
  const int width = 30;
  const int filled = std::clamp(static_cast<int>(done * width), 0, width);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // What is left at the pace so far (tqdm's estimate); "?" before any progress.
  const std::string left =
      done > 0 ? clock_text(seconds * std::max(0.0, 1.0 - done) / done) : std::string("?");
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(width, ' ');
  char eval[48] = "";
  if (has_eval_) std::snprintf(eval, sizeof eval, "  eval %.4g", eval_);
  const std::string also = by_steps_ ? std::to_string(episodes) + " episodes, " : std::string();
  std::fprintf(
      stderr, "\r%-5s [%s] %3.0f%% %lld/%lld %s [%s<%s, %s steps/s] %srecent return %.4g%s \x1b[K",
      phase_.c_str(), bar.c_str(), 100.0 * std::min(done, 1.0), static_cast<long long>(done_units),
      static_cast<long long>(total_), by_steps_ ? "steps" : "episodes", clock_text(seconds).c_str(),
      left.c_str(), rate_text(seconds > 0 ? static_cast<double>(steps) / seconds : 0.0).c_str(),
      also.c_str(), recent, eval);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (!enabled_) return;
  draw(episodes_, steps_, recent_);
  std::fprintf(stderr, "\n");
  enabled_ = false;
}

}  // namespace rl::host
