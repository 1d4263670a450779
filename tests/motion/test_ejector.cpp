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

// The pieces the run integrates: the segment holding x, its line continued past its ends by round-off
// (never the next segment's value), and the breaks where the force has a corner or a jump.
TEST(Ejector, SegmentsAndBreaks) {
  const Ejector e = stroke_ejector();  // stroke table {0, 0.05, 0.1}, stroke length 0.08
  EXPECT_EQ(ejector_segment(e, -0.01), -1);
  EXPECT_EQ(ejector_segment(e, 0.0), 0);
  EXPECT_EQ(ejector_segment(e, 0.05), 1);
  EXPECT_EQ(ejector_segment(e, 0.1), 2);
  EXPECT_DOUBLE_EQ(ejector_segment_force(e, 0, 0.05 + 1e-12), 3000.0 + 40000.0 * 1e-12);
  EXPECT_DOUBLE_EQ(ejector_segment_force(e, 1, 0.075), ejector_table_force(e, 0.075));
  EXPECT_EQ(ejector_segment_force(e, -1, 0.01), 0.0);
  EXPECT_EQ(ejector_segment_force(e, 2, 0.1), 0.0);
  EXPECT_EQ(ejector_stroke_levels(e), (std::vector<double>{0.0, 0.05, 0.08, 0.1}));
  EXPECT_TRUE(ejector_time_breaks(e).empty());
  Ejector t = e;
  t.table = EjectorTable::force_vs_time;
  t.end_time = 0.07;
  EXPECT_EQ(ejector_time_breaks(t), (std::vector<double>{0.0, 0.05, 0.07, 0.1}));
  EXPECT_EQ(ejector_stroke_levels(t), (std::vector<double>{0.08}));
  // A time table's segment comes from the piece's middle time, not the stroke.
  RigidBodyState s;
  EjectorState es = start_ejector(t, s, {});
  begin_ejector_piece(t, es, s, {}, 0.06);
  EXPECT_EQ(es.segment, 1);
  EXPECT_DOUBLE_EQ(ejector_force(t, es, s, {}, 0.06), ejector_table_force(t, 0.06));
}
