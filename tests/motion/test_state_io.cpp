#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "motion/state_io.hpp"

using namespace freeflight;
using namespace freeflight::motion;

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

// Checkpoints carry every bit: values that do not print exactly in decimal, a negative zero and a
// subnormal come back identical.
TEST(StateIo, MultibodyStateRoundTripsBitForBit) {
  MultibodyState s;
  s.main.position = {0.1, -0.0, 1.0 / 3.0};
  s.main.velocity = {4.9e-324, 1e300, -2.5};
  s.main.attitude = normalized(Quat{0.3, 0.1, -0.7, 0.2});
  s.main.omega = {std::nextafter(1.0, 2.0), 0.0, -1e-17};
  s.components = {{0.7, -0.1}, {std::acos(-1.0), 1e-5}};
  BinaryWriter w;
  write_state(w, s);
  write_state(w, EjectorState{true, {1, 2, 3}, {0, -1, 0}});
  w.put("name");
  BinaryReader r(w.bytes());
  const MultibodyState t = read_multibody_state(r);
  const EjectorState e = read_ejector_state(r);
  EXPECT_EQ(r.get_string(), "name");
  EXPECT_TRUE(r.at_end());
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(same_bits(s.main.position[i], t.main.position[i]));
    EXPECT_TRUE(same_bits(s.main.velocity[i], t.main.velocity[i]));
    EXPECT_TRUE(same_bits(s.main.omega[i], t.main.omega[i]));
  }
  EXPECT_TRUE(same_bits(s.main.attitude.y, t.main.attitude.y));
  ASSERT_EQ(t.components.size(), 2u);
  EXPECT_TRUE(same_bits(s.components[1].angle, t.components[1].angle));
  EXPECT_TRUE(e.active);
  EXPECT_EQ(e.direction_at_release, (Vec3{0, -1, 0}));
}

TEST(StateIo, TruncatedDataIsAnError) {
  BinaryWriter w;
  write_state(w, MultibodyState{});
  const std::string cut = w.bytes().substr(0, w.bytes().size() - 3);
  BinaryReader r(cut);
  EXPECT_THROW(read_multibody_state(r), std::runtime_error);
}
