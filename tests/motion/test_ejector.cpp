#include <gtest/gtest.h>

#include "core/euler.hpp"
#include "motion/ejector.hpp"

using namespace freeflight;
using namespace freeflight::motion;

namespace {
Ejector stroke_ejector() {
  Ejector e;
  e.point = {2.0, 0.3, 0.1};
  e.direction = {0.0, -1.0, 0.0};
  e.table = EjectorTable::force_vs_stroke;
  e.abscissa = {0.0, 0.05, 0.1};
  e.force = {1000.0, 3000.0, 2000.0};
  e.stroke_length = 0.08;
  return e;
}
}  // namespace

TEST(Ejector, TableInterpolatesLinearlyAndIsZeroOutside) {
  const Ejector e = stroke_ejector();
  EXPECT_DOUBLE_EQ(ejector_table_force(e, 0.025), 2000.0);
  EXPECT_DOUBLE_EQ(ejector_table_force(e, 0.075), 2500.0);
  EXPECT_EQ(ejector_table_force(e, -0.01), 0.0);
  EXPECT_EQ(ejector_table_force(e, 0.11), 0.0);
}

// Force along the store-fixed direction, moment = (point - CG) x F in inertial axes; stroke measured along
// the direction at release; the ejector ends at its stroke length.
TEST(Ejector, ForceMomentStrokeAndEnd) {
  const Ejector e = stroke_ejector();
  const Vec3 cg{1.5, 0.0, 0.0};
  RigidBodyState s;
  s.attitude = to_quat(Euler321{0.2, 0.1, -0.3});
  s.position = {4.0, 5.0, 6.0};
  EjectorState es = start_ejector(e, s, cg);
  EXPECT_TRUE(es.active);
  const Loads l0 = ejector_loads(e, es, s, cg, 0.0);
  const Vec3 dir = rotate(s.attitude, e.direction);
  EXPECT_LE(norm(l0.force - dir * 1000.0), 1e-12);
  EXPECT_LE(norm(l0.moment - cross(rotate(s.attitude, e.point - cg), l0.force)), 1e-10);
  // Move the store 0.025 m along the push direction and sideways (sideways does not count).
  s.position += dir * 0.025 + cross(dir, Vec3{1, 0, 0}) * 0.5;
  EXPECT_NEAR(ejector_stroke(e, es, s, cg), 0.025, 1e-14);
  EXPECT_NEAR(norm(ejector_loads(e, es, s, cg, 0.01).force), 2000.0, 1e-9);
  update_ejector(e, es, s, cg, 0.01);
  EXPECT_TRUE(es.active);
  s.position += dir * 0.06;
  update_ejector(e, es, s, cg, 0.02);
  EXPECT_FALSE(es.active);
  EXPECT_EQ(norm(ejector_loads(e, es, s, cg, 0.02).force), 0.0);
}
