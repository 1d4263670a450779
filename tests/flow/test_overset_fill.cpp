// The overset fill of the flow solver (flow/overset_fill.hpp) on a hand-made two-box case
// (test_overset_fill_case.hpp): the plan of a rank, a uniform stream kept through steps with receivers
// both ways, trilinear stencils exact on linear fields, orphans from their active neighbours, fresh
// cells at every time level, and loads only of active wall cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "flow/gas.hpp"
#include "flow/solver.hpp"
#include "flow/step_phases.hpp"
#include "flow/surface_loads.hpp"
#include "flow/time_stepper.hpp"
#include "test_overset_fill_case.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

using testing::box_a;
using testing::box_b;

double max_abs(const Vec5& a) {
  double m = 0.0;
  for (int c = 0; c < 5; ++c) m = std::max(m, std::abs(a[c]));
  return m;
}

// The largest |Q - expected| over the interior cells of a block.
double max_error(const FlowBlock& fb, const std::function<Vec5(const std::array<int, 3>&)>& expected) {
  double e = 0.0;
  for_each_index(fb.q.layout().interior(), [&](int i, int j, int k) {
    e = std::max(e, max_abs(get5(fb.q, i, j, k) - expected({i, j, k})));
  });
  return e;
}

TEST(OversetFillPlan, SplitsTheRunWideListByOwner) {
  std::vector<RunReceiver> list(4);
  list[0] = {0, {1, 0, 0}, false, 0, {0, 0, 0}, {}};    // both on rank 0
  list[1] = {1, {2, 0, 0}, false, 0, {3, 0, 0}, {}};    // receiver on 1, donor on 0
  list[2] = {0, {3, 0, 0}, false, 1, {4, 0, 0}, {}};    // receiver on 0, donor on 1
  list[3] = {1, {5, 0, 0}, true, 0, {0, 0, 0}, {}};     // an orphan of rank 1
  parallel::BlockDistribution d{{0, 1, 0}, {1}, 1, 2};  // rank 1 owns block 1 only
  OversetFillPlan p = build_overset_fill_plan(list, d);
  EXPECT_TRUE(p.local.empty());
  ASSERT_EQ(p.orphans.size(), 1u);
  EXPECT_EQ(p.orphans[0].block, 0u);  // local position of block 1
  ASSERT_EQ(p.peers.size(), 1u);
  EXPECT_EQ(p.peers[0].rank, 0);
  ASSERT_EQ(p.peers[0].recv.size(), 1u);
  EXPECT_EQ(p.peers[0].recv[0].cell[0], 2);
  EXPECT_EQ(p.peers[0].recv[0].block, 0u);
  ASSERT_EQ(p.peers[0].send.size(), 1u);
  EXPECT_EQ(p.peers[0].send[0].cell[0], 3);
  EXPECT_EQ(p.peers[0].send[0].donor_block, 0u);
  // Rank 0 of the same run: its own pair local, the rest the mirror image.
  d = {{0, 1, 0}, {0, 2}, 0, 2};
  p = build_overset_fill_plan(list, d);
  ASSERT_EQ(p.local.size(), 1u);
  EXPECT_TRUE(p.orphans.empty());
  ASSERT_EQ(p.peers.size(), 1u);
  EXPECT_EQ(p.peers[0].send.size(), 1u);
  EXPECT_EQ(p.peers[0].recv.size(), 1u);
  list[0].donor_block = 3;
  EXPECT_THROW(build_overset_fill_plan(list, d), std::invalid_argument);
}

struct TwoBoxes {
  testing::LocalRun run;
  OversetFill fill;
};

TwoBoxes two_boxes(const Vec5& w) {
  const testing::CutCase c = testing::two_box_case();
  const parallel::BlockDistribution d = testing::one_rank(c);
  TwoBoxes t{testing::set_up(c, d, w, gam),
             OversetFill(build_overset_fill_plan(testing::two_box_receivers(), d))};
  return t;
}

// Trilinear interpolation keeps a uniform state exactly but for round-off, the residual of a uniform
// state on Cartesian boxes is round-off: after steps with receivers both ways the stream is still there
// to 1e-14 (a few hundred operations on O(1) values), the receivers' stale start included.
TEST(OversetFill, UniformStreamThroughTwoBoxesIsKept) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.05, gam);
  TwoBoxes t = two_boxes(w_inf);
  const Vec5 q_inf = to_conserved(w_inf, gam);
  FlowBlock& b = t.run.blocks[1];
  Vec5 stale = w_inf;
  stale[p_rho] = 1.7;
  put5(b.q, 0, 3, 3, to_conserved(stale, gam));  // a receiver's old value: the fill must replace it
  Numerics num;
  num.flux.gamma = gam;
  StepControls ctl;
  ctl.cfl = 10.0;
  StepState st;
  PhaseTimes times;
  for (int s = 0; s < 5; ++s) {
    const StepOutcome o =
        advance_step(t.run.blocks, t.run.halos, num, Integrator::steady, ctl, w_inf, st, times, {}, &t.fill);
    ASSERT_FALSE(o.failed);
  }
  for (const FlowBlock& fb : t.run.blocks)
    EXPECT_LE(max_error(fb, [&](const std::array<int, 3>&) { return q_inf; }), 1e-14) << fb.grid.name();
  EXPECT_GT(times.overset, 0.0);
  EXPECT_EQ(b.dq(0, 3, 3, 0), 0.0);  // receivers are not solved
}

// p uniform, velocity uniform, density linear: every conserved component is linear in x, which the
// trilinear stencils interpolate exactly (to round-off, 1e-14 on values of order 1).
TEST(OversetFill, LinearFieldIsInterpolatedExactly) {
  const Vec5 w_inf = freestream_primitive(0.5, 0.0, 0.0, gam);
  TwoBoxes t = two_boxes(w_inf);
  const auto exact = [&](const Vec3& x) {
    Vec5 w = w_inf;
    w[p_rho] = 1.0 + 0.3 * x.x - 0.2 * x.y + 0.4 * x.z;
    return to_conserved(w, gam);
  };
  for (std::size_t b = 0; b < 2; ++b) {
    FlowBlock& fb = t.run.blocks[b];
    const testing::CartesianBox& box = b == 0 ? box_a : box_b;
    for_each_index(fb.q.layout().interior(), [&](int i, int j, int k) {
      put5(fb.q, i, j, k, exact(box.centre({i, j, k})));
    });
  }
  put5(t.run.blocks[0].q, 2, 2, 2, Vec5{2, 0, 0, 0, 9});  // A's receiver off the field before the fill
  PhaseTimes times;
  update_primitives(t.run.blocks, gam, times);
  fill_ghosts(t.run.blocks, t.run.halos, w_inf, gam, times, &t.fill);
  EXPECT_LE(max_error(t.run.blocks[0], [&](const std::array<int, 3>& c) { return exact(box_a.centre(c)); }),
            1e-14);
  const double eb =
      max_error(t.run.blocks[1], [&](const std::array<int, 3>& c) { return exact(box_b.centre(c)); });
  // B's stencils that reach A's receiver read its value before the fill (the off-field one): the fill
  // of a receiver from a receiver is one fill late, so only B's cells whose stencil misses it are exact.
  EXPECT_GT(eb, 0.01);
  // A second fill sees A's receiver interpolated: then everything is on the field.
  fill_ghosts(t.run.blocks, t.run.halos, w_inf, gam, times, &t.fill);
  EXPECT_LE(max_error(t.run.blocks[1], [&](const std::array<int, 3>& c) { return exact(box_b.centre(c)); }),
            1e-14);
  const Vec5 w = get5(t.run.blocks[1].w, 0, 0, 0);
  EXPECT_LE(max_abs(w - to_primitive(exact(box_b.centre({0, 0, 0})), gam)), 1e-14);  // W follows Q
}

// With an empty fill the step is the plain one bit for bit (the second conditions and halos change
// nothing that was not already there).
TEST(OversetFill, EmptyFillLeavesTheStepAsItWas) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.0, gam);
  testing::CutCase c = testing::two_box_case();
  const auto d = testing::one_rank(c);
  testing::LocalRun r1 = testing::set_up(c, d, w_inf, gam), r2 = testing::set_up(c, d, w_inf, gam);
  for (testing::LocalRun* r : {&r1, &r2})
    for_each_index(r->blocks[0].q.layout().interior(), [&](int i, int j, int k) {
      r->blocks[0].q(i, j, k, 0) += 0.01 * std::sin(i + 2.0 * j + 3.0 * k);
    });
  OversetFill none;
  Numerics num;
  num.flux.gamma = gam;
  StepControls ctl;
  StepState s1, s2;
  PhaseTimes times;
  advance_step(r1.blocks, r1.halos, num, Integrator::steady, ctl, w_inf, s1, times);
  advance_step(r2.blocks, r2.halos, num, Integrator::steady, ctl, w_inf, s2, times, {}, &none);
  EXPECT_EQ(r1.blocks[0].q.storage(), r2.blocks[0].q.storage());
  EXPECT_NE(r1.blocks[0].q_n.storage(), r1.blocks[0].q.storage());  // the step changed something
}

FlowBlock single_block(std::array<int, 3> n, std::vector<BoundaryRegion> regions) {
  grid::BoxParams p;
  p.cells = n;
  FlowBlock fb;
  fb.grid = grid::make_box(p);
  fb.boundaries = std::move(regions);
  initialise_block(fb, freestream_primitive(0.5, 0.0, 0.0, gam), gam);
  return fb;
}

Vec5 cell_state(const std::array<int, 3>& c, double level) {
  return {1.0 + 0.1 * c[0] + 0.01 * c[1] + level, 0.1 * c[2], -0.2, 0.05 * c[0] * c[1], 3.0 + 0.1 * c[2]};
}

TEST(OversetFill, OrphansTakeTheMeanOfTheirActiveFaceNeighbours) {
  std::vector<FlowBlock> blocks;
  blocks.push_back(single_block({4, 4, 4}, testing::all_round(BcKind::farfield, {4, 4, 4})));
  FlowBlock& fb = blocks[0];
  for_each_index(fb.q.layout().interior(), [&](int i, int j, int k) {
    put5(fb.q, i, j, k, cell_state({i, j, k}, 0));
  });
  auto& ib = fb.grid.iblank();
  ib(1, 1, 1) = ib(0, 0, 0) = ib(3, 3, 3) = grid::iblank_fringe;
  ib(0, 1, 1) = grid::iblank_hole;
  ib(2, 3, 3) = ib(3, 2, 3) = ib(3, 3, 2) = grid::iblank_hole;
  std::vector<RunReceiver> list;
  for (const std::array<int, 3>& c : {std::array<int, 3>{1, 1, 1}, {0, 0, 0}, {3, 3, 3}}) {
    RunReceiver r;
    r.cell = c;
    r.orphan = true;
    list.push_back(r);
  }
  OversetFill fill(
      build_overset_fill_plan(list, parallel::distribute_blocks(std::vector<std::int64_t>{64}, 1, 0)));
  fill.fill(blocks, gam);
  const auto mean = [&](std::initializer_list<std::array<int, 3>> cells) {
    Vec5 s{};
    for (const auto& c : cells) s = s + cell_state(c, 0);
    return (1.0 / double(cells.size())) * s;
  };
  // The hole (0, 1, 1) left out; ghosts never count, so a corner has three.
  EXPECT_LE(max_abs(get5(fb.q, 1, 1, 1) - mean({{2, 1, 1}, {1, 0, 1}, {1, 2, 1}, {1, 1, 0}, {1, 1, 2}})),
            1e-15);
  EXPECT_LE(max_abs(get5(fb.q, 0, 0, 0) - mean({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}})), 1e-15);
  EXPECT_EQ(get5(fb.q, 3, 3, 3), cell_state({3, 3, 3}, 0));  // no active neighbour: left as it was
  EXPECT_LE(max_abs(get5(fb.w, 0, 0, 0) - to_primitive(get5(fb.q, 0, 0, 0), gam)), 1e-15);
}

// Every level from the donor's same level; a ghost member takes its nearest interior cell's level; a
// fresh cell without a donor the mean of its active face neighbours' levels.
TEST(OversetFill, FreshCellsTakeEveryTimeLevel) {
  const Vec5 w_inf = freestream_primitive(0.5, 0.0, 0.0, gam);
  TwoBoxes t = two_boxes(w_inf);
  FlowBlock& a = t.run.blocks[0];
  const auto linear = [&](const Vec3& x, double level) {
    Vec5 w = w_inf;
    w[p_rho] = 1.0 + level + 0.3 * x.x - 0.2 * x.y;
    w[p_p] = 0.7 + 0.1 * level + 0.2 * x.z;
    return to_conserved(w, gam);
  };
  for_each_index(a.q.layout().interior(), [&](int i, int j, int k) {
    const Vec3 x = box_a.centre({i, j, k});
    put5(a.q, i, j, k, linear(x, 0));
    put5(a.q_n, i, j, k, linear(x, 0.1));
    put5(a.q_nm1, i, j, k, linear(x, 0.2));
  });
  a.grid.iblank()(4, 3, 3) = grid::iblank_hole;
  std::vector<RunFreshCell> fresh(3);
  fresh[0].block = 1;
  fresh[0].cell = {2, 2, 2};
  fresh[0].has_donor = true;
  // Q at the cell's centre; Q^n and Q^{n-1} where the grids stood a step earlier (here: 0.07 in -x).
  const Vec3 then_shift{-0.07, 0.0, 0.0};
  stencil_at(box_a, box_b.centre(fresh[0].cell), fresh[0].base[0], fresh[0].weights[0]);
  stencil_at(box_a, box_b.centre(fresh[0].cell) + then_shift, fresh[0].base[1], fresh[0].weights[1]);
  fresh[1].block = 1;
  fresh[1].cell = {3, 3, 3};
  fresh[1].has_donor = true;
  for (int l = 0; l < 2; ++l) {
    fresh[1].base[std::size_t(l)] = {-1, 2, 2};  // members at i = -1 (ghosts) take i = 0
    for (int n = 0; n < 8; ++n)
      fresh[1].weights[std::size_t(l)][std::size_t(n)] = 0.05 + 0.2 * (n & 1) + 0.01 * n;
  }
  fresh[2].block = 0;
  fresh[2].cell = {3, 3, 3};  // no donor
  initialise_fresh_cells(t.run.blocks, fresh, testing::one_rank(testing::two_box_case()), gam);
  const FlowBlock& b = t.run.blocks[1];
  for (int level = 0; level < 3; ++level) {
    const GhostedArray<double>& qa = level == 0 ? a.q : level == 1 ? a.q_n : a.q_nm1;
    const GhostedArray<double>& qb = level == 0 ? b.q : level == 1 ? b.q_n : b.q_nm1;
    const double lv = 0.1 * level;
    const Vec3 x = box_b.centre({2, 2, 2}) + (level == 0 ? Vec3{} : then_shift);
    EXPECT_LE(max_abs(get5(qb, 2, 2, 2) - linear(x, lv)), 1e-14) << level;
    Vec5 clamped{};
    for (int n = 0; n < 8; ++n) {
      const std::array<int, 3> m{std::max(-1 + (n & 1), 0), 2 + ((n >> 1) & 1), 2 + ((n >> 2) & 1)};
      clamped = clamped + fresh[1].weights[0][std::size_t(n)] * get5(qa, m[0], m[1], m[2]);
    }
    EXPECT_LE(max_abs(get5(qb, 3, 3, 3) - clamped), 1e-14) << level;
    Vec5 mean{};
    for (const std::array<int, 3>& m :
         {std::array<int, 3>{2, 3, 3}, {3, 2, 3}, {3, 4, 3}, {3, 3, 2}, {3, 3, 4}})  // (4, 3, 3) a hole
      mean = mean + 0.2 * get5(qa, m[0], m[1], m[2]);
    EXPECT_LE(max_abs(get5(qa, 3, 3, 3) - mean), 1e-14) << level;
  }
  EXPECT_LE(max_abs(get5(b.w, 2, 2, 2) - to_primitive(get5(b.q, 2, 2, 2), gam)), 1e-15);
}

// Holes and receivers are not solved: no residual, no dQ, Q as it was (a hole's valid state keeps the
// faces next to it finite); the residual norms count the active cells only.
TEST(OversetFill, HolesAndReceiversKeepTheirStateThroughSteps) {
  const Vec5 w_inf = freestream_primitive(0.7, 0.1, 0.0, gam);
  std::vector<FlowBlock> blocks;
  blocks.push_back(single_block({4, 4, 4}, testing::all_round(BcKind::farfield, {4, 4, 4})));
  FlowBlock& fb = blocks[0];
  for_each_index(fb.q.layout().interior(),
                 [&](int i, int j, int k) { put5(fb.q, i, j, k, to_conserved(w_inf, gam)); });
  Vec5 other = w_inf;
  other[p_rho] = 1.4;
  other[p_p] = 0.9;
  put5(fb.q, 1, 1, 1, to_conserved(other, gam));
  put5(fb.q, 2, 1, 1, to_conserved(other, gam));
  fb.grid.iblank()(1, 1, 1) = grid::iblank_hole;
  fb.grid.iblank()(2, 1, 1) = grid::iblank_fringe;
  const Vec5 q0 = get5(fb.q, 1, 1, 1);
  BlockHalos halos;
  Numerics num;
  num.flux.gamma = gam;
  StepControls ctl;
  StepState st;
  PhaseTimes times;
  OversetFill none;
  StepOutcome o;
  for (int s = 0; s < 3; ++s) {
    o = advance_step(blocks, halos, num, Integrator::steady, ctl, w_inf, st, times, {}, &none);
    ASSERT_FALSE(o.failed);
  }
  EXPECT_EQ(get5(fb.q, 1, 1, 1), q0);
  EXPECT_EQ(get5(fb.q, 2, 1, 1), q0);
  EXPECT_EQ(get5(fb.dq, 1, 1, 1), Vec5{});
  EXPECT_EQ(get5(fb.dq, 2, 1, 1), Vec5{});
  EXPECT_EQ(get5(fb.res, 2, 1, 1), Vec5{});
  EXPECT_NE(get5(fb.q, 0, 1, 1), to_conserved(w_inf, gam));  // its neighbours feel it
  EXPECT_EQ(o.block_sums[0].cells, 62);
}

// The loads' evaluation between sub-iterations fills only the ghosts a wall face reads: its wall faces'
// fluxes and the receivers are a residual evaluation's, bit for bit. B's imin side made a wall: its
// boundary cells are receivers, so the wall ghosts must mirror them as the fill leaves them.
TEST(OversetFillLoads, WallFluxesAreTheResidualEvaluationsBitForBit) {
  const Vec5 w_inf = freestream_primitive(0.6, 0.2, -0.1, gam);
  testing::CutCase c = testing::two_box_case();
  for (BoundaryRegion& r : c.boundaries[1])
    if (r.side == Side::imin) {
      r.kind = BcKind::tangent_wall;
      r.body = 0;
    }
  const parallel::BlockDistribution d = testing::one_rank(c);
  testing::LocalRun r1 = testing::set_up(c, d, w_inf, gam), r2 = testing::set_up(c, d, w_inf, gam);
  OversetFill f1(build_overset_fill_plan(testing::two_box_receivers(), d)),
      f2(build_overset_fill_plan(testing::two_box_receivers(), d));
  for (testing::LocalRun* r : {&r1, &r2})
    for (std::size_t b = 0; b < 2; ++b)
      for_each_index(r->blocks[b].q.layout().interior(), [&](int i, int j, int k) {
        Vec5 w = w_inf;
        w[p_rho] += 0.1 * std::sin(i + 2.0 * j + 3.0 * k + double(b));
        w[p_v] += 0.05 * std::cos(3.0 * i - j + k);
        put5(r->blocks[b].q, i, j, k, to_conserved(w, gam));
      });
  const Vec5 q_before = get5(r2.blocks[1].q, 0, 3, 3);
  Numerics num;
  num.flux.gamma = gam;
  evaluate_residual(r1.blocks, r1.halos, num, w_inf, &f1);
  evaluate_wall_fluxes(r2.blocks, r2.halos, num, w_inf, &f2);
  const FlowBlock &b1 = r1.blocks[1], &b2 = r2.blocks[1];
  EXPECT_EQ(b1.q.storage(), b2.q.storage());
  EXPECT_EQ(r1.blocks[0].q.storage(), r2.blocks[0].q.storage());
  int faces = 0;
  for_each_index(IndexBox{{0, 0, 0}, {1, 6, 6}}, [&](int i, int j, int k) {
    for (int m = 0; m < 5; ++m) EXPECT_EQ(b1.face_flux[0](i, j, k, m), b2.face_flux[0](i, j, k, m)) << j << k;
    ++faces;
  });
  EXPECT_EQ(faces, 36);
  // The fill moved the receivers the wall mirrors: wall ghosts left from before it would differ.
  EXPECT_NE(get5(b2.q, 0, 3, 3), q_before);
}

// A wall face counts only where its cell solves: a wall cell made a hole drops its face's force and area.
TEST(OversetFillLoads, AHoleWallCellDropsItsFace) {
  const std::array<int, 3> n{4, 4, 4};
  std::vector<BoundaryRegion> walls = testing::all_round(BcKind::tangent_wall, n);
  for (BoundaryRegion& r : walls) r.body = 0;
  FlowBlock fb = single_block(n, walls);
  for_each_index(fb.w.layout().with_ghosts(), [&](int i, int j, int k) { fb.w(i, j, k, p_p) = 0.9; });
  const double p_ref = 1.0 / gam;
  const Vec3 pts[1] = {{0.5, 0.5, 0.5}};
  std::vector<WallLoads> closed(1), open(1);
  accumulate_wall_loads(fb, p_ref, pts, closed);
  fb.grid.iblank()(0, 1, 2) = grid::iblank_hole;
  accumulate_wall_loads(fb, p_ref, pts, open);
  const double face = 0.25 * 0.25;
  EXPECT_NEAR(open[0].area, closed[0].area - face, 1e-14);
  // The imin face pushed the body towards -x with (0.9 - p_ref) face; without it the rest push +x.
  EXPECT_NEAR(open[0].force.x, (0.9 - p_ref) * face, 1e-14);
  EXPECT_LE(std::abs(closed[0].force.x), 1e-14);
  fb.grid.iblank()(0, 1, 2) = grid::iblank_fringe;  // a receiver's face does not count either
  std::vector<WallLoads> fringe(1);
  accumulate_wall_loads(fb, p_ref, pts, fringe);
  EXPECT_EQ(fringe[0].area, open[0].area);
}

}  // namespace
}  // namespace freeflight::flow
