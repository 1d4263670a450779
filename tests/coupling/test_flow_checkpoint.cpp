// The flow checkpoint carries frame C (X_C, V_C) and every body's pose in C with its screw velocity
// (format 3), bit for bit; a format 2 file (before them) still reads, with the frame at rest at the
// origin and no bodies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "coupling/flow_checkpoint.hpp"
#include "test_files.hpp"

using namespace freeflight;
using namespace freeflight::coupling;
namespace fs = std::filesystem;

namespace {

motion::BodyKinematics body(double angle, const Vec3& t, const Vec3& v, const Vec3& w) {
  const Quat q = normalized(Quat{std::cos(angle / 2), 0.3 * std::sin(angle / 2), std::sin(angle / 2), -0.2});
  return {RigidTransform::from(q, t), v, w};
}

FlowCheckpoint sample() {
  FlowCheckpoint cp;
  cp.meta.stop_reason = "";
  cp.run.state.steps_done = 2;
  cp.run.state.time = 0.25;
  cp.run.state.have_previous = true;
  cp.run.state.dt_previous = 0.125;
  cp.run.first_l2 = {1e-3, 2e-3, 3e-3, 4e-3, 5e-3};
  cp.run.history = {{1, 0.125, {1, 2, 3, 4, 5}}, {2, 0.25, {6, 7, 8, 9, 10}}};
  cp.run.frame_offset = {-12.5, 0.75, 1.0 / 3.0};
  cp.run.frame_velocity = {-0.8, -0.01, 1e-17};
  cp.run.bodies = {body(0.3, {1.0, -2.0, 0.5}, {0.1, -0.2, 0.3}, {0.0, 0.0, 0.7}),
                   body(-1.1, {0.0, 0.1, -0.2}, {}, {0.01, 0.02, -0.03})};
  cp.q = {{1.0, 2.0, 3.0}, {4.0, 5.0}};
  cp.q_prev = {{-1.0, -2.0, -3.0}, {-4.0, -5.0}};
  return cp;
}

}  // namespace

TEST(FlowCheckpoint, FrameAndBodyPosesRoundTripBitForBit) {
  const fs::path f = test::scratch_dir("ff_test_flow_checkpoint_", "round_trip") / "flow.checkpoint";
  const FlowCheckpoint cp = sample();
  write_flow_checkpoint(f, cp);
  const FlowCheckpoint back = read_flow_checkpoint(f);
  EXPECT_EQ(back.run.frame_offset, cp.run.frame_offset);
  EXPECT_EQ(back.run.frame_velocity, cp.run.frame_velocity);
  ASSERT_EQ(back.run.bodies.size(), 2u);
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_EQ(back.run.bodies[b].pose.R, cp.run.bodies[b].pose.R);
    EXPECT_EQ(back.run.bodies[b].pose.t, cp.run.bodies[b].pose.t);
    EXPECT_EQ(back.run.bodies[b].velocity, cp.run.bodies[b].velocity);
    EXPECT_EQ(back.run.bodies[b].omega, cp.run.bodies[b].omega);
  }
  // The fields around them are where they were.
  EXPECT_EQ(back.run.state.steps_done, 2);
  EXPECT_EQ(back.run.state.dt_previous, 0.125);
  EXPECT_EQ(back.run.first_l2, cp.run.first_l2);
  ASSERT_EQ(back.run.history.size(), 2u);
  EXPECT_EQ(back.run.history[1].l2, cp.run.history[1].l2);
  EXPECT_EQ(back.q, cp.q);
  EXPECT_EQ(back.q_prev, cp.q_prev);
  // No bodies and a frame at rest read back as such.
  FlowCheckpoint none = sample();
  none.run.bodies.clear();
  none.run.frame_offset = none.run.frame_velocity = {};
  write_flow_checkpoint(f, none);
  const FlowCheckpoint back_none = read_flow_checkpoint(f);
  EXPECT_TRUE(back_none.run.bodies.empty());
  EXPECT_EQ(back_none.run.frame_velocity, Vec3{});
  EXPECT_EQ(back_none.q, none.q);
}

// A format 2 file written by the freeflight before frame C: the fuzz seed of a two-block BDF2 run
// (fuzz/seed-decks/flow_two_blocks.toml, 3 steps) as it was then, kept in tests/coupling/data.
TEST(FlowCheckpoint, AFormatTwoFileReadsWithTheFrameAtRestAndNoBodies) {
  const fs::path f = fs::path(FREEFLIGHT_SOURCE_DIR) / "tests/coupling/data/flow_checkpoint_v2.checkpoint";
  const std::string bytes = test::slurp(f);
  ASSERT_GE(bytes.size(), 16u);
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + 12, 4);
  ASSERT_EQ(version, 2u);
  const FlowCheckpoint cp = read_flow_checkpoint(f);
  EXPECT_EQ(cp.run.frame_offset, Vec3{});
  EXPECT_EQ(cp.run.frame_velocity, Vec3{});
  EXPECT_TRUE(cp.run.bodies.empty());
  EXPECT_EQ(cp.q.size(), 2u);
  EXPECT_EQ(cp.run.state.steps_done, 3);
  EXPECT_EQ(cp.run.history.size(), 3u);
  EXPECT_TRUE(cp.run.state.have_previous);
}
