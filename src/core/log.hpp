#pragma once
// Messages to the user. Only rank 0 prints (DESIGN.md "Parallelism"); the rank is set once at start-up
// by the parallel layer, so this header needs no MPI.

#include <fmt/core.h>

#include <cstdio>
#include <utility>

namespace freeflight::log {

enum class Level { quiet, normal, verbose };

struct Settings {
  int rank = 0;
  Level level = Level::normal;
};
Settings& settings();

inline bool is_root() { return settings().rank == 0; }

// Progress and summaries, on stdout; silenced by --quiet.
template <class... Args>
void info(fmt::format_string<Args...> f, Args&&... args) {
  if (!is_root() || settings().level == Level::quiet) return;
  fmt::print(stdout, f, std::forward<Args>(args)...);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

// Warnings and errors, on stderr; never silenced.
template <class... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
  if (!is_root()) return;
  fmt::print(stderr, f, std::forward<Args>(args)...);
  std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace freeflight::log
