// The two-dimensional path (flow/planar.hpp): which blocks take it, a residual equal to the
// three-dimensional one bit for bit, and the steady ramp converging to the same field by both paths.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "flow/block_pose.hpp"
#include "flow/gas.hpp"
#include "flow/planar.hpp"
#include "flow/step_phases.hpp"
#include "flow/time_stepper.hpp"
#include "grid/generators.hpp"
#include "multiblock_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;
const Vec5 w_inf = freestream_primitive(2.5, 0.0, 0.0, gam);

const std::array<BcKind, 6> ramp_bcs{BcKind::supersonic_inflow, BcKind::extrapolation, BcKind::tangent_wall,
                                     BcKind::extrapolation,     BcKind::symmetry,      BcKind::symmetry};

// The ramp of examples/ramp, small, `nk` cells thick, cut into `pieces`.
testing::CutCase ramp_case(int nk, std::vector<testing::Piece> pieces = {},
                           const std::array<BcKind, 6>& bcs = ramp_bcs) {
  grid::RampParams p;
  p.cells = {40, 16, nk};
  if (pieces.empty()) pieces = {{{{0, 0, 0}, p.cells}}};
  return testing::cut(grid::make_ramp(p), pieces, bcs);
}

FlowBlock ramp_block(int nk, const std::array<BcKind, 6>& bcs = ramp_bcs) {
  testing::CutCase c = ramp_case(nk, {}, bcs);
  testing::LocalRun run = testing::set_up(c, testing::one_rank(c), w_inf, gam);
  return std::move(run.blocks[0]);
}

TEST(PlanarPath, AOneCellThickBlockBetweenSymmetryPlanesIsPlanar) {
  FlowBlock fb = ramp_block(1);
  EXPECT_EQ(span_of(fb, w_inf), Span::planar);
}

TEST(PlanarPath, EverythingElseStaysThreeDimensional) {
  FlowBlock thick = ramp_block(2);
  EXPECT_EQ(span_of(thick, w_inf), Span::three_d) << "two cells thick";
  std::array<BcKind, 6> far = ramp_bcs;
  far[5] = BcKind::extrapolation;
  FlowBlock open = ramp_block(1, far);
  EXPECT_EQ(span_of(open, w_inf), Span::three_d) << "kmax not a symmetry plane";
  FlowBlock fb = ramp_block(1);
  EXPECT_EQ(span_of(fb, freestream_primitive(2.5, 0.0, 0.01, gam)), Span::three_d) << "sideslip";
  // A grid moving across its planes: a grid flux through them.
  GridPose across = fb.pose;
  across.velocity = {0.1, 0.0, 0.05};
  set_grid_pose(fb, across);
  EXPECT_EQ(span_of(fb, w_inf), Span::three_d) << "grid flux through the planes";
  GridPose in_plane = fb.pose;
  in_plane.velocity = {0.1, -0.2, 0.0};
  set_grid_pose(fb, in_plane);
  EXPECT_EQ(span_of(fb, w_inf), Span::planar) << "in-plane grid motion";
  // A plane tilted out of the coordinate axes (the grid turned about x).
  FlowBlock tilted = ramp_block(1);
  GridPose turned = tilted.pose;
  turned.pose.R =
      Mat3{{{1.0, 0.0, 0.0}, {0.0, std::cos(0.3), -std::sin(0.3)}, {0.0, std::sin(0.3), std::cos(0.3)}}};
  set_grid_pose(tilted, turned);
  EXPECT_EQ(span_of(tilted, w_inf), Span::three_d) << "planes not across a coordinate axis";
}

TEST(PlanarPath, TheResidualIsTheThreeDimensionalOneBitForBit) {
  FlowBlock fb = ramp_block(1);
  // A state with structure: the free stream with a smooth in-plane disturbance.
  const auto n = fb.cells();
  for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i) {
      Vec5 w = w_inf;
      w[0] *= 1.0 + 0.1 * std::sin(0.3 * i) * std::cos(0.5 * j);
      w[1] *= 1.0 - 0.05 * std::cos(0.2 * i + 0.1 * j);
      w[2] = 0.1 * std::sin(0.4 * j);
      w[4] *= 1.0 + 0.2 * std::cos(0.25 * i);
      put5(fb.q, i, j, 0, to_conserved(w, gam));
    }
  Numerics num;
  num.flux.gamma = gam;
  compute_primitives(fb, gam);
  apply_boundaries(fb, w_inf, gam);
  fb.span = Span::three_d;
  compute_residual(fb, num);
  const GhostedArray<double> three_d = fb.res;
  fb.span = span_of(fb, w_inf);
  ASSERT_EQ(fb.span, Span::planar);
  std::fill(fb.res.storage().begin(), fb.res.storage().end(), -1.0);
  compute_residual(fb, num);
  for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i)
      for (int c = 0; c < 5; ++c) ASSERT_EQ(fb.res(i, j, 0, c), three_d(i, j, 0, c));
}

TEST(PlanarPath, TheSpanMirrorIsTheSymmetryRule) {
  FlowBlock fb = ramp_block(1);
  const auto n = fb.cells();
  // Any state, a velocity across the planes included: the mirror must be the rule's for every value.
  for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i) {
      Vec5 w = w_inf;
      w[0] *= 1.0 + 0.1 * std::sin(0.3 * i + 0.2 * j);
      w[2] = 0.1 * std::sin(0.4 * j);
      w[3] = 0.07 * std::cos(0.3 * i - 0.1 * j);
      w[4] *= 1.0 + 0.2 * std::cos(0.25 * i);
      put5(fb.q, i, j, 0, to_conserved(w, gam));
    }
  compute_primitives(fb, gam);
  const GhostedArray<double> before = fb.w;
  fb.span = Span::three_d;
  apply_boundaries(fb, w_inf, gam);
  const GhostedArray<double> by_rule = fb.w;
  fb.w = before;
  fb.span = span_of(fb, w_inf);
  ASSERT_EQ(fb.span, Span::planar);
  ASSERT_EQ(span_axis(fb), 2);
  apply_boundaries(fb, w_inf, gam);
  ASSERT_EQ(fb.w.storage().size(), by_rule.storage().size());
  for (std::size_t e = 0; e < by_rule.storage().size(); ++e)
    ASSERT_EQ(fb.w.storage()[e], by_rule.storage()[e]) << e;
  // The span's ghosts were written: the mirror image of the one cell, on both layers of both sides.
  for (const int k : {-2, -1, 1, 2}) {
    EXPECT_EQ(fb.w(5, 7, k, 3), -fb.w(5, 7, 0, 3));
    EXPECT_EQ(fb.w(5, 7, k, 0), fb.w(5, 7, 0, 0));
  }
}

TEST(PlanarPath, AMoveResetsTheSpanUntilTheNextLook) {
  FlowBlock fb = ramp_block(1);
  fb.span = span_of(fb, w_inf);
  ASSERT_EQ(fb.span, Span::planar);
  GridPose across = fb.pose;
  across.velocity = {0.1, 0.0, 0.05};
  set_grid_pose(fb, across);
  EXPECT_EQ(fb.span, Span::three_d) << "a span kept past a move would take the mirror of planes that moved";
}

// refresh_spans looks once for a steady free stream, again when the free stream or the grid's motion
// changes: a sideslip that appears (a pinned flight's free stream changes every step) ends the planar path.
TEST(PlanarPath, RefreshSpansLooksAgainWhenTheFreeStreamOrTheMotionChanges) {
  std::vector<FlowBlock> blocks;
  blocks.push_back(ramp_block(1));
  Numerics num;
  num.two_dimensional = true;
  refresh_spans(blocks, num, w_inf);
  EXPECT_EQ(blocks[0].span, Span::planar);
  refresh_spans(blocks, num, w_inf);
  EXPECT_EQ(blocks[0].span, Span::planar);
  refresh_spans(blocks, num, freestream_primitive(2.5, 0.0, 0.01, gam));
  EXPECT_EQ(blocks[0].span, Span::three_d) << "sideslip";
  refresh_spans(blocks, num, w_inf);
  EXPECT_EQ(blocks[0].span, Span::planar);
  GridPose across = blocks[0].pose;
  across.velocity = {0.1, 0.0, 0.05};
  set_grid_pose(blocks[0], across);
  refresh_spans(blocks, num, w_inf);
  EXPECT_EQ(blocks[0].span, Span::three_d) << "grid flux through the planes";
  GridPose in_plane = blocks[0].pose;
  in_plane.velocity = {0.1, 0.0, 0.0};
  set_grid_pose(blocks[0], in_plane);
  refresh_spans(blocks, num, w_inf);
  EXPECT_EQ(blocks[0].span, Span::planar) << "a move must make the next refresh look again";
  num.two_dimensional = false;
  refresh_spans(blocks, num, w_inf);
  EXPECT_EQ(blocks[0].span, Span::three_d) << "two_dimensional off";
}

struct Converged {
  long steps = 0;
  std::vector<FlowBlock> blocks;
};

// The steady ramp to `orders` below its first residual, on two pieces (an interface between them).
Converged converge(bool two_dimensional, double orders) {
  testing::CutCase c = ramp_case(1, {{{{0, 0, 0}, {22, 16, 1}}}, {{{22, 0, 0}, {40, 16, 1}}}});
  testing::LocalRun run = testing::set_up(c, testing::one_rank(c), w_inf, gam);
  Numerics num;
  num.flux.gamma = gam;
  num.limiter = Limiter::minmod;
  num.two_dimensional = two_dimensional;
  StepControls ctl;
  ctl.cfl = 20.0;
  ctl.inner = 6;
  StepState st;
  PhaseTimes times;
  Converged out;
  double first = 0.0;
  const auto sum = [](const std::array<double, 5>& l2) { return l2[0] + l2[1] + l2[2] + l2[3] + l2[4]; };
  for (long s = 0; s < 4000; ++s) {
    const StepOutcome o = advance_step(run.blocks, run.halos, num, Integrator::steady, ctl, w_inf, st, times);
    EXPECT_FALSE(o.failed);
    if (o.failed) break;
    if (s == 0) first = sum(o.l2);
    out.steps = s + 1;
    if (sum(o.l2) < std::pow(10.0, -orders) * first) break;
  }
  for (const FlowBlock& fb : run.blocks) EXPECT_EQ(fb.span, two_dimensional ? Span::planar : Span::three_d);
  out.blocks = std::move(run.blocks);
  return out;
}

TEST(PlanarPath, TheSteadyRampConvergesToTheThreeDimensionalField) {
  omp_set_num_threads(1);
  const Converged planar = converge(true, 11.0);
  const Converged full = converge(false, 11.0);
  ASSERT_LT(planar.steps, 4000);
  ASSERT_LT(full.steps, 4000);
  // Both fields are converged 11 orders; they are one answer to far below the discretisation error.
  double dev = 0.0;
  for (std::size_t b = 0; b < planar.blocks.size(); ++b) {
    const FlowBlock& a = planar.blocks[b];
    const FlowBlock& f = full.blocks[b];
    for_each_index(a.grid.cell_box(), [&](int i, int j, int k) {
      for (int c = 0; c < 5; ++c)
        dev = std::max(dev, std::abs(a.q(i, j, k, c) - f.q(i, j, k, c)) / (std::abs(f.q(i, j, k, c)) + 1.0));
    });
    // No velocity across the planes by either path.
    for_each_index(a.grid.cell_box(), [&](int i, int j, int k) { EXPECT_EQ(a.q(i, j, k, 3), 0.0); });
  }
  EXPECT_LT(dev, 1e-9);
  std::printf(
      "[ planar ] steady ramp 40 x 16 x 1, 11 orders: %ld steps two-dimensional, %ld three-dimensional; "
      "largest difference %.2e\n",
      planar.steps, full.steps, dev);
}

}  // namespace
}  // namespace freeflight::flow
