// Frame C and the bodies' poses (coupling/frame_motion.hpp): in pinned mode the followed reference point
// stays fixed in C and the frame moves at its velocity; in every mode a grid point's grid speed is its
// inertial velocity (the finite difference of its inertial position), and a block in no body moves at V_C.

#include <gtest/gtest.h>

#include <cmath>

#include "coupling/frame_motion.hpp"

using namespace freeflight;
using namespace freeflight::coupling;

namespace {

FlowBodyConfig oscillating_store() {
  FlowBodyConfig b;
  b.name = "store";
  b.blocks = {1};
  b.reference_point = {0.4, 0.1, 0.0};
  motion::OscillationMotion m;
  m.point = {0.25, 0.0, 0.0};
  m.axis = normalized(Vec3{0.1, 0.2, 1.0});
  m.mean_angle = 0.05;
  m.amplitude = 0.2;
  m.frequency = 1.3;
  m.phase = 0.4;
  m.plunge_direction = {0.0, 1.0, 0.0};
  m.plunge_amplitude = 0.3;
  m.plunge_phase = -0.2;
  b.motion = m;
  return b;
}

// The inertial position of body point x_b at t.
Vec3 inertial_point(const FrameConfig& f, const std::vector<FlowBodyConfig>& bodies, double t,
                    const Vec3& xb) {
  const FrameState s = frame_state(f, bodies, t);
  return s.in_c[0].pose.apply(xb) + s.offset;
}

}  // namespace

TEST(FrameMotion, PinnedFrameHoldsTheReferencePoint) {
  const std::vector<FlowBodyConfig> bodies = {oscillating_store()};
  FrameConfig f;
  f.follow_body = 0;
  const Vec3 start = frame_state(f, bodies, 0.0).reference_point(bodies, 0);
  for (double t : {0.3, 1.1, 2.7}) {
    const FrameState s = frame_state(f, bodies, t);
    // The point is where it was, to round-off, and the frame moves with it.
    EXPECT_LT(norm(s.reference_point(bodies, 0) - start), 1e-14) << t;
    EXPECT_LT(norm(s.in_c[0].velocity_at(s.reference_point(bodies, 0))), 1e-14) << t;
    const double h = 1e-5;
    const Vec3 dx = (frame_state(f, bodies, t + h).offset - frame_state(f, bodies, t - h).offset) / (2 * h);
    EXPECT_LT(norm(dx - s.velocity), 1e-8) << t;  // V_C = dX_C/dt (central difference: O(h^2) ~ 1e-10)
  }
}

TEST(FrameMotion, GridSpeedIsTheInertialVelocityInEveryMode) {
  const std::vector<FlowBodyConfig> bodies = {oscillating_store()};
  FrameConfig pinned, moving;
  pinned.follow_body = 0;
  moving.velocity = {-0.7, 0.1, 0.0};
  for (const FrameConfig& f : {FrameConfig{}, pinned, moving}) {
    FlowBlockSet set;
    set.pieces = {{0, IndexBox{{0, 0, 0}, {1, 1, 1}}}, {1, IndexBox{{0, 0, 0}, {1, 1, 1}}}};
    set.distribution.local = {0, 1};
    const std::vector<int> of = body_of_blocks(bodies, 2);
    const double t = 0.9;
    const FrameState s = frame_state(f, bodies, t);
    const std::vector<flow::GridPose> poses = grid_poses(set, of, s);
    ASSERT_EQ(poses.size(), 2u);
    // Block 0 is fixed in C: identity pose, grid speed V_C.
    EXPECT_LT(norm(poses[0].pose.t), 1e-15);
    EXPECT_LT(norm(poses[0].velocity - s.velocity), 1e-15);
    // A point of block 1: x_t at its C position is the rate of change of its inertial position.
    const Vec3 xb{0.9, -0.3, 0.2};
    const double h = 1e-5;
    const Vec3 v_fd = (inertial_point(f, bodies, t + h, xb) - inertial_point(f, bodies, t - h, xb)) / (2 * h);
    const Vec3 x_c = poses[1].pose.apply(xb);
    EXPECT_LT(norm(poses[1].velocity_at(x_c) - v_fd), 1e-8);
  }
}

TEST(FrameMotion, TranslatingFrameAtRestIsTheInertialFrame) {
  const std::vector<FlowBodyConfig> bodies = {oscillating_store()};
  const FrameState s = frame_state(FrameConfig{}, bodies, 1.7);
  EXPECT_EQ(norm(s.offset), 0.0);
  EXPECT_EQ(norm(s.in_c[0].pose.t - s.inertial[0].pose.t), 0.0);
  EXPECT_EQ(norm(s.in_c[0].velocity - s.inertial[0].velocity), 0.0);
}
