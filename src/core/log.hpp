#pragma once
// Messages to the user. Only rank 0 prints (DESIGN.md "Parallelism"); the rank is set once at start-up
// by the parallel layer, so this header needs no MPI.

#include <fmt/core.h>

#include <cstdio>
#include <string>
#include <utility>

namespace freeflight::log {

enum class Level { quiet, normal, verbose };

struct Settings {
  int rank = 0;
  Level level = Level::normal;
  std::FILE* run_log = nullptr;  // rank 0's copy of every message, --quiet or not (app/run_log.hpp)
};
Settings& settings();

inline bool is_root() { return settings().rank == 0; }

inline void copy_to_run_log(const std::string& text) {
  if (std::FILE* copy = settings().run_log) {
    std::fputs(text.c_str(), copy);
    std::fputc('\n', copy);
    std::fflush(copy);
  }
}

// Progress and summaries, on stdout; silenced by --quiet.
template <class... Args>
void info(fmt::format_string<Args...> f, Args&&... args) {
  if (!is_root()) return;
  const std::string text = fmt::format(f, std::forward<Args>(args)...);
  copy_to_run_log(text);
  if (settings().level == Level::quiet) return;
  std::fputs(text.c_str(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

// Warnings and errors, on stderr; never silenced.
template <class... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
  if (!is_root()) return;
  const std::string text = fmt::format(f, std::forward<Args>(args)...);
  copy_to_run_log(text);
  std::fputs(text.c_str(), stderr);
  std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace freeflight::log
