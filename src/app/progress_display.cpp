#include "app/progress_display.hpp"

#include <fmt/format.h>

namespace freeflight::app {

namespace {
std::string clock_text(double seconds) {
  if (seconds < 0 || seconds > 1e7) return "--:--";
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}
}  // namespace

ProgressDisplay::ProgressDisplay(bool live, double log_interval_s, std::FILE* out)
    : m_live(live), m_log_interval(log_interval_s), m_out(out) {}

std::string ProgressDisplay::format(const coupling::ProgressInfo& p, double elapsed) const {
  const long done = p.step - m_first_step;
  const double rate = elapsed > 0 && done > 0 ? done / elapsed : 0.0;
  std::string s =
      p.total_steps > 0 ? fmt::format("step {}/{}", p.step, p.total_steps) : fmt::format("step {}", p.step);
  s += p.end_time > 0 ? fmt::format("  t {:.4g}/{:.4g}", p.time, p.end_time)
                      : fmt::format("  t {:.4g}", p.time);
  if (p.residual >= 0) s += fmt::format("  res {:.3e}", p.residual);
  s += fmt::format("  {:.1f} steps/s", rate);
  // ETA from steps when the count is known, else from simulated time.
  double eta = -1;
  if (rate > 0 && p.total_steps > 0) {
    eta = (p.total_steps - p.step) / rate;
  } else if (p.end_time > 0 && p.time > 0 && elapsed > 0) {
    eta = elapsed * (p.end_time - p.time) / p.time;
  }
  if (eta >= 0) s += "  ETA " + clock_text(eta);
  if (!p.note.empty()) s += "  " + p.note;
  return s;
}

void ProgressDisplay::update(const coupling::ProgressInfo& p) {
  const auto now = Clock::now();
  if (m_first_step < 0) {
    m_first_step = p.step - 1;
    m_start = now;
  }
  m_last = p;
  const double since = std::chrono::duration<double>(now - m_last_print).count();
  const bool first = m_first_step == p.step - 1;
  const bool last = p.total_steps > 0 && p.step >= p.total_steps;
  // 10 redraws a second are plenty on a terminal; logs get a line every interval.
  if (!first && !last && since < (m_live ? 0.1 : m_log_interval)) return;
  m_last_print = now;
  const std::string line = format(p, std::chrono::duration<double>(now - m_start).count());
  if (m_live) {
    fmt::print(m_out, "\r{:<100}", line);
    m_drawn = true;
  } else {
    fmt::print(m_out, "{}\n", line);
  }
  std::fflush(m_out);
}

void ProgressDisplay::finish() {
  if (m_live && m_drawn) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - m_start).count();
    fmt::print(m_out, "\r{:<100}\n", format(m_last, elapsed));
    std::fflush(m_out);
  }
  m_drawn = false;
}

}  // namespace freeflight::app
