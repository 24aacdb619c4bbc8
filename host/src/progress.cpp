#include "progress.hpp"

#include <algorithm>
#include <cstdio>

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

void Progress::draw(int64_t episodes, int64_t steps, double recent) {
  const double done =
      static_cast<double>(by_steps_ ? steps : episodes) / static_cast<double>(total_);
  const int width = 30;
  const int filled = std::clamp(static_cast<int>(done * width), 0, width);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(width, ' ');
  char eval[48] = "";
  if (has_eval_) std::snprintf(eval, sizeof eval, "  eval %.4g", eval_);
  std::fprintf(stderr,
               "\r%-5s [%s] %3.0f%%  %lld episodes  %.0f steps/s  recent return %.3f%s \x1b[K",
               phase_.c_str(), bar.c_str(), 100.0 * std::min(done, 1.0),
               static_cast<long long>(episodes), seconds > 0 ? steps / seconds : 0.0, recent, eval);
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
