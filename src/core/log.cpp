#include "core/log.hpp"

#include <cerrno>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace freeflight::log {

namespace {

struct RunLog {
  bool collecting = false;  // between start_run_log and close_run_log
  std::string pending;      // lines logged before the file opened
  std::FILE* file = nullptr;
  std::filesystem::path path;
};

RunLog& run_log() {
  static RunLog r;
  return r;
}

std::function<void()>& live_line_end() {
  static std::function<void()> f;
  return f;
}

void to_run_log(std::string_view line) {
  RunLog& r = run_log();
  if (!r.collecting) return;
  if (!r.file) {
    r.pending.append(line);
    r.pending.push_back('\n');
    return;
  }
  // A failed write to the log is not worth stopping a run for: it would lose more than the log.
  std::fwrite(line.data(), 1, line.size(), r.file);
  std::fputc('\n', r.file);
  std::fflush(r.file);
}

void to_console(std::FILE* stream, std::string_view line) {
  std::fwrite(line.data(), 1, line.size(), stream);
  std::fputc('\n', stream);
  std::fflush(stream);
}

}  // namespace

Settings& settings() {
  static Settings s;
  return s;
}

void info_line(std::string_view line) {
  if (!is_root()) return;
  end_live_line();  // first: the progress it follows goes out before it, on the console and in the log
  to_run_log(line);
  if (settings().level != Level::quiet) to_console(stdout, line);
}

void warn_line(std::string_view line) {
  if (!is_root()) return;
  end_live_line();
  to_run_log(line);
  to_console(stderr, line);
}

void set_live_line(std::function<void()> end) { live_line_end() = std::move(end); }

void end_live_line() {
  // Taken out first: the function may print, and must not be called again from inside.
  std::function<void()> end = std::move(live_line_end());
  live_line_end() = nullptr;
  if (end) end();
}

void start_run_log() {
  RunLog& r = run_log();
  r.collecting = true;
  r.pending.clear();
}

void open_run_log(const std::filesystem::path& file, bool append) {
  RunLog& r = run_log();
  if (r.file) return;
  r.file = std::fopen(file.c_str(), append ? "a" : "w");
  if (!r.file)
    throw RunError(fmt::format("{}: cannot write the run log: {}", file.string(), std::strerror(errno)));
  r.path = file;
  r.collecting = true;
  std::fwrite(r.pending.data(), 1, r.pending.size(), r.file);
  std::fflush(r.file);
  r.pending.clear();
}

bool run_log_open() { return run_log().file != nullptr; }

void run_log_line(std::string_view line) {
  if (is_root()) to_run_log(line);
}

void close_run_log() {
  RunLog& r = run_log();
  if (r.file) std::fclose(r.file);
  r = RunLog{};
}

}  // namespace freeflight::log
