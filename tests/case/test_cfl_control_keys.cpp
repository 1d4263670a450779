// The [time] keys of the automatic CFL control (docs/case-reference.md): defaults, tuning, and off for
// unsteady runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "case/case.hpp"
#include "coupling/flow_run.hpp"

namespace freeflight::deck {
namespace {

namespace fs = std::filesystem;

Case load(const std::string& name, const std::string& time_table) {
  const fs::path dir = fs::temp_directory_path() / "ff_test_cfl_control_keys";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".toml");
  std::ofstream(file) << R"([case]
type = "flow"
name = "keys"

[freestream]
mach = 2.0

[[block]]
generator = "box"
cells = [4, 4, 2]
  [[block.boundary]]
  kind = "supersonic_inflow"
  face = "imin"
  [[block.boundary]]
  kind = "extrapolation"
  face = "imax"
  [[block.boundary]]
  kind = "tangent_wall"
  face = "jmin"
  [[block.boundary]]
  kind = "extrapolation"
  face = "jmax"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmin"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmax"

[time]
)" << time_table;
  return load_case(file);
}

TEST(CflControlKeys, OnByDefaultForSteadyRuns) {
  const Case c = load("defaults", "steps = 3\n");
  ASSERT_TRUE(c.flow);
  const freeflight::flow::CflSettings& s = c.flow->time.cfl_control;
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.growth, 1.5);
  EXPECT_EQ(s.cut, 0.5);
  EXPECT_EQ(s.max, 1000.0);
  EXPECT_EQ(s.min, 0.1);
}

TEST(CflControlKeys, TunedOrSwitchedOff) {
  const Case c =
      load("tuned", "steps = 3\ncfl = 2\ncfl_growth = 1.2\ncfl_cut = 0.25\ncfl_max = 50\ncfl_min = 0.5\n");
  const freeflight::flow::CflSettings& s = c.flow->time.cfl_control;
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.growth, 1.2);
  EXPECT_EQ(s.cut, 0.25);
  EXPECT_EQ(s.max, 50.0);
  EXPECT_EQ(s.min, 0.5);
  EXPECT_FALSE(load("off", "steps = 3\ncfl_adapt = false\n").flow->time.cfl_control.enabled);
  // A starting CFL above the default ceiling raises the ceiling rather than refusing the deck.
  EXPECT_EQ(load("high", "steps = 3\ncfl = 5000\n").flow->time.cfl_control.max, 5000.0);
}

TEST(CflControlKeys, UnsteadyRunsUseTheirTimeStep) {
  const Case c = load("bdf2", "steps = 3\nintegrator = \"bdf2\"\ndt = 0.1\n");
  EXPECT_FALSE(c.flow->time.cfl_control.enabled);
}

}  // namespace
}  // namespace freeflight::deck
