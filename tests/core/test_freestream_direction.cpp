// The free stream's direction against the sentences of docs/case-reference.md that users write decks
// from: "alpha: the stream turns from +x towards +y", "beta: the stream turns towards +z (from the right
// wing)". The flow solver (flow/gas.hpp) and the trajectory code both use this one function.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/constants.hpp"
#include "core/frames.hpp"
#include "core/freestream_direction.hpp"

using namespace freeflight;

namespace {

constexpr double tol = 1e-15;  // a few ulps of 1: the components are products of two sines or cosines

std::string case_reference() {
  std::ifstream in(std::string(FREEFLIGHT_SOURCE_DIR) + "/docs/case-reference.md");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FreestreamDirection, DocumentedSentencesArePresent) {
  const std::string doc = case_reference();
  ASSERT_FALSE(doc.empty());
  EXPECT_NE(doc.find("| `beta` | angle | 0 | sideslip: the stream turns towards +z;"), std::string::npos);
  EXPECT_NE(doc.find("sideslip: the stream turns towards +z (from the right wing)"), std::string::npos);
  EXPECT_EQ(doc.find("towards -z"), std::string::npos);
  EXPECT_EQ(doc.find("towards −z"), std::string::npos);
}

TEST(FreestreamDirection, PositiveSideslipTurnsTheStreamTowardsPlusZ) {
  const double beta = 3 * constants::deg;
  const Vec3 d = freestream_direction(0.0, beta);
  EXPECT_NEAR(d.x, std::cos(beta), tol);
  EXPECT_NEAR(d.y, 0.0, tol);
  EXPECT_NEAR(d.z, std::sin(beta), tol);
  EXPECT_GT(d.z, 0.0);
  // From the right wing: in the G&C axes (y along the right wing) the air moves towards -y, from the
  // right wing to the left.
  EXPECT_LT(to_gandc(d).y, 0.0);
}

TEST(FreestreamDirection, PositiveAlphaTurnsTheStreamFromPlusXTowardsPlusY) {
  const double alpha = 5 * constants::deg;
  const Vec3 d = freestream_direction(alpha, 0.0);
  EXPECT_NEAR(d.x, std::cos(alpha), tol);
  EXPECT_NEAR(d.y, std::sin(alpha), tol);
  EXPECT_NEAR(d.z, 0.0, tol);
}

TEST(FreestreamDirection, IsAUnitVectorWithBothAngles) {
  const Vec3 d = freestream_direction(5 * constants::deg, -3 * constants::deg);
  EXPECT_NEAR(norm(d), 1.0, tol);
  EXPECT_LT(d.z, 0.0);  // negative sideslip: towards -z
}

}  // namespace
