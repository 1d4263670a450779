#include <gtest/gtest.h>

#include "flow/grid_motion.hpp"
#include "motion/pose_source.hpp"

using namespace freeflight;

// The pose source of today's [block.motion] rotation turns the grid exactly as the legacy grid motion's
// Rodrigues matrix does (flow::rotation_matrix), about the same point: the replacement moves the same
// vertices. Both are the same rotation written two ways; round-off only.
TEST(ConstantRatePose, EqualsTheLegacyRodriguesRotation) {
  const Vec3 omega{0.2, -0.7, 1.3}, point{0.5, -1.0, 2.0};
  const motion::ConstantRateMotion m{{}, omega, point};
  for (double t : {0.0, 0.01, 0.8, 3.5, 40.0}) {
    const motion::BodyKinematics k = motion::evaluate(m, t);
    const Mat3 r = flow::rotation_matrix(omega, t);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(k.pose.R(a, b), r(a, b), 2e-15) << t;
    for (const Vec3 x : {Vec3{1, 2, 3}, Vec3{-4, 0.5, 0}, point}) {
      const Vec3 legacy = r * (x - point) + point;
      EXPECT_NEAR(norm(k.pose.apply(x) - legacy), 0.0, 1e-14) << t;
      // Same grid speed as the legacy motion's omega x (x - point).
      EXPECT_NEAR(norm(k.velocity_at(legacy) - cross(omega, legacy - point)), 0.0, 1e-14) << t;
    }
  }
}
