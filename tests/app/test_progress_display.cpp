#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/progress_display.hpp"
#include "app/results_folder.hpp"
#include "core/log.hpp"

using namespace freeflight;
using app::ConsoleProgress;

namespace {
std::string read_all(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

coupling::ProgressInfo flow_step(long step, long total, double residual, double target) {
  coupling::ProgressInfo p;
  p.step = step;
  p.total_steps = total;
  p.residual = residual;
  p.residual_target = target;
  return p;
}
}  // namespace

TEST(ProgressDisplay, LogModePrintsPlainLinesWithStepTimeResidual) {
  std::FILE* f = std::tmpfile();
  std::vector<std::string> logged;
  {
    app::ProgressDisplay d(ConsoleProgress::lines, 1e9, f,
                           [&](const std::string& l) { logged.push_back(l); });
    for (long s = 1; s <= 10; ++s) d.update({s, 10, 0.5 * s, 5.0, 1e-3 / s, ""});
    d.finish();
  }
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_NE(out.find("step 1/10  t 0.5/5  res 1.000e-03"), std::string::npos) << out;
  EXPECT_NE(out.find("step 10/10  t 5/5  res 1.000e-04"), std::string::npos) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos);  // no terminal control in logs
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2);
  ASSERT_EQ(logged.size(), 2u);  // the run log gets the same lines
  EXPECT_EQ(logged[1] + "\n", out.substr(out.find("step 10/10")));
}

TEST(ProgressDisplay, LogModeEndsWithTheStepARunStoppedAt) {
  // A residual target ends the run at step 7 of 10: its state is the last line, in the log too.
  std::FILE* f = std::tmpfile();
  std::vector<std::string> logged;
  {
    app::ProgressDisplay d(ConsoleProgress::lines, 1e9, f,
                           [&](const std::string& l) { logged.push_back(l); });
    for (long s = 1; s <= 7; ++s) d.update(flow_step(s, 10, std::pow(10.0, -double(s)), 1e-7));
    d.finish();
  }
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_NE(out.find("step 7/10"), std::string::npos) << out;
  ASSERT_FALSE(logged.empty());
  EXPECT_EQ(logged.back().rfind("step 7/10", 0), 0u) << logged.back();
}

TEST(ProgressDisplay, LiveModeRedrawsOneLineAndEndsIt) {
  std::FILE* f = std::tmpfile();
  {
    app::ProgressDisplay d(ConsoleProgress::live, 1.0, f);
    d.update({1, -1, 0.1, 2.0, -1, "Mach 0.85"});
    d.finish();
  }
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_EQ(out.front(), '\r');
  EXPECT_NE(out.find("Mach 0.85"), std::string::npos);
  EXPECT_EQ(out.find("res"), std::string::npos);  // no residual in a trajectory run
  EXPECT_EQ(out.back(), '\n');
}

TEST(ProgressDisplay, AMessageEndsTheLiveLineFirst) {
  // The run's summary comes through the log while the live line is on the screen: the line is ended
  // (with the latest state) before it, and not drawn again after it.
  std::FILE* f = std::tmpfile();
  const log::Level level = log::settings().level;
  log::settings().level = log::Level::quiet;  // the message itself stays off the test's stdout
  std::string after_message;
  {
    app::ProgressDisplay d(ConsoleProgress::live, 1.0, f);
    d.update({1, 3, 0.1, -1, 0.5, ""});
    d.update({2, 3, 0.2, -1, 0.25, ""});
    log::info("phases (wall s): ...");
    after_message = read_all(f);
    d.finish();
  }
  log::settings().level = level;
  const std::string out = read_all(f);
  std::fclose(f);
  ASSERT_FALSE(after_message.empty());
  EXPECT_EQ(after_message.back(), '\n');
  EXPECT_NE(after_message.rfind("step 2/3"), std::string::npos) << after_message;
  EXPECT_EQ(out, after_message);  // finish() adds nothing: the line was already ended
}

TEST(ProgressDisplay, EtaFollowsTheResidualTrendToItsTarget) {
  // Residual falling 0.1 orders a step towards 1e-4 (reached at step 40 of 1000), one step a second:
  // at step 20 the run ends in about 20 s, not in the 980 s left to step 1000.
  app::ProgressDisplay d(ConsoleProgress::none);
  for (long s = 1; s <= 20; ++s) d.update(flow_step(s, 1000, std::pow(10.0, -0.1 * double(s)), 1e-4));
  const std::string line = d.format(flow_step(20, 1000, std::pow(10.0, -2.0), 1e-4), 19.0);
  EXPECT_NE(line.find("ETA 0:20 to res 1e-04"), std::string::npos) << line;
  // Without a target the step count decides.
  const std::string no_target = d.format(flow_step(20, 1000, 1e-2, -1), 19.0);
  EXPECT_NE(no_target.find("ETA 16:20"), std::string::npos) << no_target;
}

TEST(ProgressDisplay, EtaWithATargetButNoFallingTrendIsABound) {
  app::ProgressDisplay d(ConsoleProgress::none);
  for (long s = 1; s <= 20; ++s) d.update(flow_step(s, 100, 0.5, 1e-6));
  const std::string line = d.format(flow_step(20, 100, 0.5, 1e-6), 19.0);
  EXPECT_NE(line.find("ETA at most 1:20"), std::string::npos) << line;
}

TEST(ProgressDisplay, LiveOnlyOnATerminalOutsideMpirun) {
  EXPECT_EQ(app::console_progress(false, true, true, false, "xterm"), ConsoleProgress::live);
  // mpirun gives its ranks a pseudo-terminal on stdout even when its own output goes to a file, and
  // none on stderr: plain lines then.
  EXPECT_EQ(app::console_progress(false, true, false, false, "xterm"), ConsoleProgress::lines);
  EXPECT_EQ(app::console_progress(false, true, true, true, "xterm"), ConsoleProgress::lines);
  EXPECT_EQ(app::console_progress(false, false, true, false, "xterm"), ConsoleProgress::lines);
  EXPECT_EQ(app::console_progress(false, true, true, false, "dumb"), ConsoleProgress::lines);
  EXPECT_EQ(app::console_progress(false, true, true, false, nullptr), ConsoleProgress::live);
  EXPECT_EQ(app::console_progress(true, true, true, false, "xterm"), ConsoleProgress::none);
}

TEST(OutputDir, DefaultIsNextToTheDeck) {
  EXPECT_EQ(app::default_output_dir("examples/ramp/ramp.toml"),
            std::filesystem::path("examples/ramp/ramp-results"));
}
