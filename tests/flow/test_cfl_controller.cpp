// The automatic CFL control's decisions (flow/cfl_controller.hpp), one rule each.
#include <gtest/gtest.h>

#include "flow/cfl_controller.hpp"

namespace freeflight::flow {
namespace {

TEST(CflController, GrowsWhileTheResidualFallsUpToTheCeiling) {
  CflSettings s;
  s.growth = 2.0;
  s.max = 30.0;
  EXPECT_EQ(cfl_after_good_step(s, 10.0, 0.9, 1.0), 20.0);
  EXPECT_EQ(cfl_after_good_step(s, 20.0, 0.9, 1.0), 30.0);
  EXPECT_EQ(cfl_after_good_step(s, 30.0, 0.9, 1.0), 30.0);
  EXPECT_EQ(cfl_after_good_step(s, 50.0, 0.9, 1.0), 50.0) << "a CFL the user set above the ceiling is kept";
}

TEST(CflController, HoldsOnASmallRiseAndCutsOnAMarkedOne) {
  CflSettings s;  // rise limit 1.5, cut 0.5, floor 0.1
  EXPECT_EQ(cfl_after_good_step(s, 10.0, 1.2, 1.0), 10.0);
  EXPECT_EQ(cfl_after_good_step(s, 10.0, 1.6, 1.0), 5.0);
  EXPECT_EQ(cfl_after_good_step(s, 0.15, 1.6, 1.0), 0.1) << "a rise never cuts below the floor";
}

TEST(CflController, TheFirstStepAndADisabledControlKeepTheCfl) {
  CflSettings s;
  EXPECT_EQ(cfl_after_good_step(s, 10.0, 0.5, 0.0), 10.0);
  s.enabled = false;
  EXPECT_EQ(cfl_after_good_step(s, 10.0, 0.5, 1.0), 10.0);
  EXPECT_FALSE(cfl_after_failed_step(s, 10.0));
}

TEST(CflController, AFailedStepIsRedoneWithACutUntilTheFloor) {
  CflSettings s;
  s.cut = 0.5;
  s.min = 1.0;
  ASSERT_TRUE(cfl_after_failed_step(s, 4.0));
  EXPECT_EQ(*cfl_after_failed_step(s, 4.0), 2.0);
  EXPECT_EQ(*cfl_after_failed_step(s, 2.0), 1.0);
  EXPECT_FALSE(cfl_after_failed_step(s, 1.0)) << "0.5 is below the floor: the run stops";
}

}  // namespace
}  // namespace freeflight::flow
