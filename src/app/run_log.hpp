#pragma once
// The run log, `<results>/run.log`: every message the console showed (the deck summary, restart notes,
// phase times, how the run ended, errors), whether --quiet or not, and at the end the exit status. A
// restart appends to it. Rank 0 only.

#include <cstdio>
#include <filesystem>

namespace freeflight::app {

class RunLog {
 public:
  RunLog() = default;
  // Opens (appends to) the file and copies log messages into it (core/log.hpp) until closed.
  explicit RunLog(const std::filesystem::path& file);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;
  // Writes "exit status N (meaning)" and stops copying.
  void close(int exit_status);

 private:
  std::FILE* m_file = nullptr;
};

}  // namespace freeflight::app
