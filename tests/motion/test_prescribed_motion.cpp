#include <gtest/gtest.h>

#include "motion/prescribed_motion.hpp"

using namespace freeflight::motion;

// The generic store's fin 1 of thesis Appendix B.4: a triangle of rate 0 -> 0.9 rad/s -> 0 over 0.3 s,
// then the additional cycle with -0.9 rad/s that brings it back to zero.
TEST(PrescribedMotion, ThesisAppendixB4FinDeploysAndReturns) {
  const std::vector<MotionCycle> cycles{{0.0, 0.15, 0.15, 0.3, 0.9}, {0.304, 0.454, 0.454, 0.604, -0.9}};
  for (const MotionCycle& c : cycles) EXPECT_TRUE(is_valid(c));
  // Areas of the triangles, exact in binary to a few ulps.
  EXPECT_NEAR(prescribed_kinematics(cycles, 0.3).angle, 0.135, 1e-15);
  EXPECT_NEAR(prescribed_kinematics(cycles, 0.302).angle, 0.135, 1e-15);
  EXPECT_NEAR(prescribed_kinematics(cycles, 0.7).angle, 0.0, 1e-15);
  EXPECT_NEAR(prescribed_kinematics(cycles, 0.15).rate, 0.9, 1e-15);
  EXPECT_NEAR(prescribed_kinematics(cycles, 0.454).rate, -0.9, 1e-12);
  EXPECT_EQ(prescribed_kinematics(cycles, -1.0).angle, 0.0);
}

// Angle is the integral of rate and rate the integral of acceleration, through every phase of a true
// trapezoid: checked by the trapezoid rule at a fine step, whose error (h^2/12 |rate''|, with rate'' = 0
// inside phases and bounded jumps at the 4 corners) is below 1e-9 here.
TEST(PrescribedMotion, AngleIntegratesRateAndRateIntegratesAcceleration) {
  const std::vector<MotionCycle> cycles{{0.1, 0.3, 0.6, 0.7, 2.0}, {1.0, 1.05, 1.2, 1.5, -1.0}};
  const double h = 1e-5;
  double angle = 0, rate = 0;
  HingeKinematics prev = prescribed_kinematics(cycles, 0.0);
  for (double t = h; t <= 2.0; t += h) {
    const HingeKinematics k = prescribed_kinematics(cycles, t);
    angle += 0.5 * h * (prev.rate + k.rate);
    rate += 0.5 * h * (prev.acceleration + k.acceleration);
    prev = k;
    ASSERT_NEAR(angle, k.angle, 1e-9) << t;
    // Acceleration jumps: the rule errs by up to h/2 * |jump| at each corner; the jumps sum to 107 rad/s^2.
    ASSERT_NEAR(rate, k.rate, 0.5 * h * 107.0) << t;
  }
  EXPECT_NEAR(prev.angle,
              2.0 * (0.6 - 0.3) + 0.5 * 2.0 * 0.2 + 0.5 * 2.0 * 0.1 - (0.15 + 0.5 * 0.05 + 0.5 * 0.3), 1e-12);
}

TEST(PrescribedMotion, RejectsInfiniteAccelerationsAndReversedTimes) {
  EXPECT_FALSE(is_valid({0.0, 0.0, 0.1, 0.2, 1.0}));
  EXPECT_FALSE(is_valid({0.0, 0.2, 0.1, 0.3, 1.0}));
  EXPECT_FALSE(is_valid({0.0, 0.1, 0.3, 0.3, 1.0}));
}
