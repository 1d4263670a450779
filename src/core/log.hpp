#pragma once
// Messages to the user. Only rank 0 prints (DESIGN.md "Parallelism"); the rank is set once at start-up
// by the parallel layer, so this header needs no MPI.
//
// A run also keeps a run log: every line the console shows (whatever --quiet says) goes to it, and the
// program's exit status ends it. Lines logged before the results folder exists wait in memory until
// the log file opens (a run that stops on bad input writes nothing, so they are then dropped).

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string_view>
#include <utility>

namespace freeflight::log {

enum class Level { quiet, normal, verbose };

struct Settings {
  int rank = 0;
  Level level = Level::normal;
};
Settings& settings();

inline bool is_root() { return settings().rank == 0; }

// One finished line (no newline) to the console stream and to the run log. Rank 0 only.
void info_line(std::string_view line);
void warn_line(std::string_view line);

// Progress and summaries, on stdout; silenced by --quiet (the run log still gets them).
template <class... Args>
void info(fmt::format_string<Args...> f, Args&&... args) {
  if (!is_root()) return;
  info_line(fmt::format(f, std::forward<Args>(args)...));
}

// Warnings and errors, on stderr; never silenced.
template <class... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
  if (!is_root()) return;
  warn_line(fmt::format(f, std::forward<Args>(args)...));
}

// A line redrawn in place on the terminal (the progress display) is open: before anything else prints,
// `end` is called to finish it with a newline, so no message is glued to it. An empty function closes it.
void set_live_line(std::function<void()> end);
// Finishes the live line now, if one is open.
void end_live_line();

// The run log. `start_run_log` makes lines wait in memory from now on; `open_run_log` writes them to
// `file` (appended to when `append`, e.g. on a restart) and every later line with them; a failure to open
// throws RunError. `run_log_line` writes to the run log only (progress lines, the exit status).
// `close_run_log` ends it; lines waiting in memory with no file opened are dropped.
void start_run_log();
void open_run_log(const std::filesystem::path& file, bool append);
bool run_log_open();
void run_log_line(std::string_view line);
void close_run_log();

}  // namespace freeflight::log
