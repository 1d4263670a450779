// The [numerics] keys of implicit operator reuse (docs/case-reference.md, flow/operator_reuse.hpp): off by
// default, parsed into the step controls, kept there by [time], carried by the schedule's controls.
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

}  // namespace
}  // namespace freeflight::deck
