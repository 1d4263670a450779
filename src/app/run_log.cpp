#include "app/run_log.hpp"

#include <fmt/format.h>

#include <chrono>
#include <ctime>

#include "core/log.hpp"

namespace freeflight::app {

namespace {
const char* meaning(int status) {
  switch (status) {
    case 0:
      return "success";
    case 2:
      return "bad input";
    case 3:
      return "run failed";
    case 130:
      return "interrupted by SIGINT, checkpoint written";
    case 143:
      return "interrupted by SIGTERM, checkpoint written";
    default:
      return "failure";
  }
}
}  // namespace

RunLog::RunLog(const std::filesystem::path& file) : m_file(std::fopen(file.c_str(), "a")) {
  // A log that cannot be opened must not stop the run: the results are what matters.
  if (!m_file) return;
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  fmt::print(m_file, "---- freeflight run, {}\n", when);
  std::fflush(m_file);
  log::settings().run_log = m_file;
}

RunLog::~RunLog() {
  if (log::settings().run_log == m_file) log::settings().run_log = nullptr;
  if (m_file) std::fclose(m_file);
}

void RunLog::close(int exit_status) {
  if (!m_file) return;
  log::settings().run_log = nullptr;
  fmt::print(m_file, "exit status {} ({})\n", exit_status, meaning(exit_status));
  std::fclose(m_file);
  m_file = nullptr;
}

}  // namespace freeflight::app
