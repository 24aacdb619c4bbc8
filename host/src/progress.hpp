// rl/host/progress.hpp — a one-line progress bar on a terminal.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace rl::host {

class Progress {
 public:
  // `total` in episodes, or in steps when `by_steps`. Disabled: does nothing.
  Progress(bool enabled, std::string phase, int64_t total, bool by_steps);
  ~Progress();
  // Called after each episode; redraws at most every 100 ms.
  void update(int64_t episodes, int64_t steps, double recent_mean_return);
  void finish();
  // The mean return of the latest periodic evaluation, shown from now on.
  void set_eval(double mean_return) {
    eval_ = mean_return;
    has_eval_ = true;
  }

 private:
  void draw(int64_t episodes, int64_t steps, double recent);
  bool enabled_;
  std::string phase_;
  int64_t total_;
  bool by_steps_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
  int64_t episodes_ = 0, steps_ = 0;
  double recent_ = 0.0;
  double eval_ = 0.0;
  bool has_eval_ = false;
};

}  // namespace rl::host
