// The [numerics] keys that are step controls (docs/case-reference.md): implicit operator reuse
// (flow/operator_reuse.hpp) and the update limit. Off by default, parsed into the step controls, kept there
// by [time], carried by the schedule's controls; the update limit may also be set by a schedule entry.
// And the two switches that are on by default: the two-dimensional path and the positivity fallback.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "case/case.hpp"
#include "coupling/flow_run.hpp"

namespace freeflight::deck {
namespace {

namespace fs = std::filesystem;

Case load(const std::string& name, const std::string& numerics, const std::string& time = "steps = 3\n") {
  const fs::path dir = fs::temp_directory_path() / "ff_test_operator_reuse_keys";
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

[numerics]
)" << numerics << "\n[time]\n"
                      << time;
  return load_case(file);
}

TEST(OperatorReuseKeys, OffByDefault) {
  const Case c = load("defaults", "");
  ASSERT_TRUE(c.flow);
  const flow::OperatorReusePolicy& p = c.flow->time.controls.reuse;
  EXPECT_EQ(p.rebuild_every, 1);
  EXPECT_EQ(p.rebuild_on_stall, 0.0);
  EXPECT_FALSE(p.reuses());
}

TEST(OperatorReuseKeys, ParsedAndKeptThroughTheTimeTableAndTheSchedule) {
  const Case c =
      load("set", "operator_rebuild_every = 5\noperator_rebuild_on_stall = 0.98\n",
           "steps = 30\ncfl = 3\ninner_iterations = 2\n[[time.schedule]]\nat_step = 10\ncfl = 20\n");
  ASSERT_TRUE(c.flow);
  const flow::StepControls& base = c.flow->time.controls;
  EXPECT_EQ(base.reuse.rebuild_every, 5);
  EXPECT_EQ(base.reuse.rebuild_on_stall, 0.98);
  EXPECT_EQ(base.cfl, 3.0);
  const flow::StepControls later = flow::controls_at(base, c.flow->time.schedule, 12);
  EXPECT_EQ(later.cfl, 20.0);
  EXPECT_EQ(later.reuse.rebuild_every, 5);
  EXPECT_EQ(later.reuse.rebuild_on_stall, 0.98);
}

TEST(UpdateLimitKeys, ABaseFromNumericsAndAScheduleEntryThatChangesItFromItsStep) {
  const std::string unsteady = "integrator = \"bdf2\"\ndt = 0.1\nsteps = 30\n";
  const Case off = load("limit_off", "", unsteady);
  ASSERT_TRUE(off.flow);
  EXPECT_EQ(off.flow->time.controls.update_limit, 0.0);
  const Case c = load("limit_on", "update_limit = 0.3\n",
                      unsteady +
                          "[[time.schedule]]\nat_step = 10\nupdate_limit = 0.5\n"
                          "[[time.schedule]]\nat_step = 20\nupdate_limit = 0\n");
  ASSERT_TRUE(c.flow);
  const flow::StepControls& base = c.flow->time.controls;
  EXPECT_EQ(base.update_limit, 0.3);
  EXPECT_EQ(flow::controls_at(base, c.flow->time.schedule, 9).update_limit, 0.3);
  EXPECT_EQ(flow::controls_at(base, c.flow->time.schedule, 10).update_limit, 0.5);
  EXPECT_EQ(flow::controls_at(base, c.flow->time.schedule, 25).update_limit, 0.0);
  // A limit of 1 would let an update take all of a cell's pressure: refused, naming the key.
  try {
    load("limit_bad", "", unsteady + "[[time.schedule]]\nat_step = 10\nupdate_limit = 1.0\n");
    ADD_FAILURE() << "update_limit = 1 was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("update_limit"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0 <= f < 1"), std::string::npos) << e.what();
  }
}

TEST(NumericsSwitches, TheTwoDimensionalPathAndThePositivityFallbackAreOnUnlessTurnedOff) {
  const Case on = load("switches_default", "");
  ASSERT_TRUE(on.flow);
  EXPECT_TRUE(on.flow->numerics.two_dimensional);
  EXPECT_TRUE(on.flow->numerics.flux.positivity_fallback);
  const Case off = load("switches_off", "two_dimensional = false\npositivity_fallback = false\n");
  ASSERT_TRUE(off.flow);
  EXPECT_FALSE(off.flow->numerics.two_dimensional);
  EXPECT_FALSE(off.flow->numerics.flux.positivity_fallback);
  try {
    load("switches_bad", "positivity_fallback = \"yes\"\n");
    ADD_FAILURE() << "a string for a boolean was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("positivity_fallback"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace freeflight::deck
