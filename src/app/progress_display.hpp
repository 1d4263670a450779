#pragma once
// Shows a run's progress: on a terminal a live line redrawn in place (step, simulated time, residual,
// steps/s, ETA); otherwise (a log file, a batch job) a plain line every few seconds.

#include <chrono>
#include <cstdio>

#include "coupling/run_context.hpp"

namespace freeflight::app {

class ProgressDisplay {
 public:
  // `live`: redraw one line in place (stdout is a terminal). `log_interval`: seconds between plain lines.
  ProgressDisplay(bool live, double log_interval_s = 5.0, std::FILE* out = stdout);
  void update(const coupling::ProgressInfo& p);
  // Ends the live line so the next output starts on a fresh line.
  void finish();

 private:
  std::string format(const coupling::ProgressInfo& p, double elapsed) const;
  using Clock = std::chrono::steady_clock;
  bool m_live;
  double m_log_interval;
  std::FILE* m_out;
  Clock::time_point m_start = Clock::now();
  Clock::time_point m_last_print{};
  long m_first_step = -1;
  bool m_drawn = false;
  coupling::ProgressInfo m_last{};
};

}  // namespace freeflight::app
