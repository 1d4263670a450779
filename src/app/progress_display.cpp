#include "app/progress_display.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/log.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::app {

namespace {

std::string clock_text(double seconds) {
  if (seconds < 0 || seconds > 1e7) return "--:--";
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

// Points of the residual trend kept: enough to smooth a noisy history, few enough to follow a change of
// convergence rate.
constexpr std::size_t trend_points = 50;
// Fewer points than this give no trend yet.
constexpr std::size_t trend_min_points = 5;

// Least-squares slope of log10(residual) per step; NaN without enough points.
double trend_slope(const std::vector<std::pair<long, double>>& pts) {
  if (pts.size() < trend_min_points) return std::nan("");
  double sx = 0, sy = 0;
  for (const auto& [x, y] : pts) {
    sx += double(x);
    sy += y;
  }
  const double n = double(pts.size()), mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (const auto& [x, y] : pts) {
    sxx += (double(x) - mx) * (double(x) - mx);
    sxy += (double(x) - mx) * (y - my);
  }
  return sxx > 0 ? sxy / sxx : std::nan("");
}

}  // namespace

ConsoleProgress console_progress(bool quiet, bool stdout_is_terminal, bool stderr_is_terminal, bool launcher,
                                 const char* term) {
  if (quiet) return ConsoleProgress::none;
  const bool dumb = term && std::strcmp(term, "dumb") == 0;
  return stdout_is_terminal && stderr_is_terminal && !launcher && !dumb ? ConsoleProgress::live
                                                                        : ConsoleProgress::lines;
}

ConsoleProgress console_progress(bool quiet) {
  return console_progress(quiet, isatty(fileno(stdout)) != 0, isatty(fileno(stderr)) != 0,
                          parallel::started_by_launcher(), std::getenv("TERM"));
}

ProgressDisplay::ProgressDisplay(ConsoleProgress mode, double log_interval_s, std::FILE* out,
                                 LineSink log_line)
    : m_mode(mode), m_log_interval(log_interval_s), m_out(out), m_log_line(std::move(log_line)) {}

ProgressDisplay::~ProgressDisplay() { log::set_live_line(nullptr); }

double ProgressDisplay::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - m_start).count();
}

ProgressDisplay::Eta ProgressDisplay::eta(const coupling::ProgressInfo& p, double rate,
                                          double elapsed) const {
  if (!(rate > 0)) return {};
  const double by_steps = p.total_steps > 0 ? double(p.total_steps - p.step) : -1;
  if (p.residual_target > 0 && p.residual > 0) {
    // A residual target may end the run before its step count: estimate from the residual's trend.
    const double slope = trend_slope(m_trend);
    const double need = std::log10(p.residual_target) - std::log10(p.residual);  // < 0 while above it
    if (std::isfinite(slope) && slope < 0) {
      const double to_target = std::max(0.0, need / slope);
      if (by_steps < 0 || to_target < by_steps) return {to_target / rate, Eta::Kind::to_target};
      return {by_steps / rate, Eta::Kind::steps};  // the trend meets the target only after the last step
    }
    // No falling trend (yet): the step count bounds it, nothing better is known.
    if (by_steps >= 0) return {by_steps / rate, Eta::Kind::at_most};
    return {};
  }
  if (by_steps >= 0) return {by_steps / rate, Eta::Kind::steps};
  // No step count: from simulated time.
  if (p.end_time > 0 && p.time > m_first_time)
    return {elapsed * (p.end_time - p.time) / (p.time - m_first_time), Eta::Kind::steps};
  return {};
}

std::string ProgressDisplay::format(const coupling::ProgressInfo& p, double elapsed) const {
  const long done = p.step - m_first_step;
  const double rate = elapsed > 0 && done > 0 ? done / elapsed : 0.0;
  std::string s =
      p.total_steps > 0 ? fmt::format("step {}/{}", p.step, p.total_steps) : fmt::format("step {}", p.step);
  s += p.end_time > 0 ? fmt::format("  t {:.4g}/{:.4g}", p.time, p.end_time)
                      : fmt::format("  t {:.4g}", p.time);
  if (p.residual >= 0) s += fmt::format("  res {:.3e}", p.residual);
  if (rate > 0) s += fmt::format("  {:.1f} steps/s", rate);  // none at the first step: no interval yet
  const Eta e = eta(p, rate, elapsed);
  switch (e.kind) {
    case Eta::Kind::none:
      break;
    case Eta::Kind::steps:
      s += "  ETA " + clock_text(e.seconds);
      break;
    case Eta::Kind::to_target:
      s += fmt::format("  ETA {} to res {:.0e}", clock_text(e.seconds), p.residual_target);
      break;
    case Eta::Kind::at_most:
      s += "  ETA at most " + clock_text(e.seconds);
      break;
  }
  if (!p.note.empty()) s += "  " + p.note;
  return s;
}

void ProgressDisplay::plain_line() {
  const std::string line = format(m_last, elapsed());
  if (m_mode == ConsoleProgress::lines) {
    fmt::print(m_out, "{}\n", line);
    std::fflush(m_out);
  }
  if (m_log_line) m_log_line(line);
  m_line_current = true;
  m_last_line = Clock::now();
}

// Before any message prints, the live line is ended (redrawn with the latest state) and the latest state
// goes out as a plain line, so the message follows the progress it belongs after.
void ProgressDisplay::hook_messages() {
  log::set_live_line([this] {
    if (m_drawn) {
      fmt::print(m_out, "\r{:<100}\n", format(m_last, elapsed()));
      std::fflush(m_out);
      m_drawn = false;
    }
    if (!m_line_current) plain_line();
  });
}

void ProgressDisplay::update(const coupling::ProgressInfo& p) {
  const auto now = Clock::now();
  if (m_first_step < 0) {
    // The rate counts from the first report on, so setting up the run does not slow it.
    m_first_step = p.step;
    m_first_time = p.time;
    m_start = now;
  }
  m_last = p;
  m_line_current = false;
  if (p.residual > 0) {
    if (m_trend.size() == trend_points) m_trend.erase(m_trend.begin());
    m_trend.emplace_back(p.step, std::log10(p.residual));
  }
  const bool first = m_first_step == p.step;
  const bool last = p.total_steps > 0 && p.step >= p.total_steps;
  // 10 redraws a second are plenty on a terminal; logs get a line every interval.
  if (m_mode == ConsoleProgress::live &&
      (first || last || now - m_last_draw >= std::chrono::milliseconds(100))) {
    fmt::print(m_out, "\r{:<100}", format(p, std::chrono::duration<double>(now - m_start).count()));
    std::fflush(m_out);
    m_drawn = true;
    m_last_draw = now;
  }
  if (first || last || std::chrono::duration<double>(now - m_last_line).count() >= m_log_interval)
    plain_line();
  hook_messages();
}

void ProgressDisplay::finish() {
  if (m_first_step >= 0) log::end_live_line();
  log::set_live_line(nullptr);
}

}  // namespace freeflight::app
