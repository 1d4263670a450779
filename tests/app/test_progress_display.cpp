#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "app/output_dir.hpp"
#include "app/progress_display.hpp"

using namespace freeflight;

namespace {
std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}
}  // namespace

TEST(ProgressDisplay, LogModePrintsPlainLinesWithStepTimeResidual) {
  std::FILE* f = std::tmpfile();
  app::ProgressDisplay d(false, 1e9, f);  // huge interval: only the first and the last step print
  for (long s = 1; s <= 10; ++s) d.update({s, 10, 0.5 * s, 5.0, 1e-3 / s, ""});
  d.finish();
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_NE(out.find("step 1/10  t 0.5/5  res 1.000e-03"), std::string::npos) << out;
  EXPECT_NE(out.find("step 10/10  t 5/5  res 1.000e-04"), std::string::npos) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos);  // no terminal control in logs
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2);
}

TEST(ProgressDisplay, LiveModeRedrawsOneLineAndEndsIt) {
  std::FILE* f = std::tmpfile();
  app::ProgressDisplay d(true, 1.0, f);
  d.update({1, -1, 0.1, 2.0, -1, "Mach 0.85"});
  d.finish();
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_EQ(out.front(), '\r');
  EXPECT_NE(out.find("Mach 0.85"), std::string::npos);
  EXPECT_EQ(out.find("res"), std::string::npos);  // no residual in a trajectory run
  EXPECT_EQ(out.back(), '\n');
}

TEST(OutputDir, DefaultIsNextToTheDeck) {
  EXPECT_EQ(app::default_output_dir("examples/ramp/ramp.toml"),
            std::filesystem::path("examples/ramp/ramp-results"));
}
