#pragma once
// Shows a run's progress: on a terminal a live line redrawn in place (step, simulated time, residual,
// steps/s, ETA); otherwise (a log file, a batch job, mpirun) a plain line every few seconds. The run log
// (core/log.hpp) gets the plain lines in every case. Any message printed while a live line is open first
// ends it, so a summary never sticks to it.

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "coupling/run_context.hpp"

namespace freeflight::app {

enum class ConsoleProgress { live, lines, none };

// The console mode for this process: live only when stdout and stderr are both terminals, no MPI
// launcher started it (parallel::started_by_launcher: mpirun hands its ranks a pseudo-terminal even when
// its own output goes to a file) and TERM is not "dumb"; none with --quiet.
ConsoleProgress console_progress(bool quiet);
// The same decision from its inputs (`term`: the TERM variable, may be null).
ConsoleProgress console_progress(bool quiet, bool stdout_is_terminal, bool stderr_is_terminal,
                                 bool under_mpi_launcher, const char* term);

class ProgressDisplay {
 public:
  using LineSink = std::function<void(const std::string&)>;
  // `log_interval`: seconds between plain lines. `log_line`: receives every plain line (the run log).
  explicit ProgressDisplay(ConsoleProgress mode, double log_interval_s = 5.0, std::FILE* out = stdout,
                           LineSink log_line = {});
  ~ProgressDisplay();
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  void update(const coupling::ProgressInfo& p);
  // Ends the live line and writes the latest state as a plain line where it was not yet.
  void finish();

  // The line shown for `p` after `elapsed` seconds of this run (public for tests).
  std::string format(const coupling::ProgressInfo& p, double elapsed) const;

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed() const;
  void plain_line();
  void hook_messages();
  // When the run ends: from the step count, from the residual's trend towards its target (which may end
  // the run first), or only bounded by the step count when the residual shows no falling trend.
  struct Eta {
    enum class Kind { none, steps, to_target, at_most };
    double seconds = -1;
    Kind kind = Kind::none;
  };
  Eta eta(const coupling::ProgressInfo& p, double rate, double elapsed) const;

  ConsoleProgress m_mode;
  double m_log_interval;
  std::FILE* m_out;
  LineSink m_log_line;
  Clock::time_point m_start = Clock::now();
  Clock::time_point m_last_draw{}, m_last_line{};
  long m_first_step = -1;  // step and simulated time of the first report: rates count from there
  double m_first_time = 0.0;
  bool m_drawn = false;        // a live line is on the screen, not ended
  bool m_line_current = true;  // the latest state was written as a plain line
  coupling::ProgressInfo m_last{};
  // Recent (step, log10 residual): the trend that estimates when a residual target is met.
  std::vector<std::pair<long, double>> m_trend;
};

}  // namespace freeflight::app
