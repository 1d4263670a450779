// A uniform stream stays uniform on a perturbed grid, static, translating and rotating (discrete GCL).
#include <gtest/gtest.h>
#include <omp.h>

#include "flow/gas.hpp"
#include "flow/time_stepper.hpp"
#include "flow_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

double max_deviation(const FlowBlock& fb, const Vec5& q_inf) {
  double dev = 0.0;
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    for (int c = 0; c < 5; ++c)
      dev = std::max(dev, std::abs(fb.q(i, j, k, c) - q_inf[c]) / (std::abs(q_inf[c]) + 1.0));
  });
  return dev;
}

struct Case {
  GridMotion motion;
  Integrator integ;
};

double run_free_stream(const Case& c, int steps, Scheme scheme, double dt = 0.2) {
  const std::array<int, 3> n{7, 6, 5};
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.05, gam);
  std::vector<FlowBlock> blocks(1);
  blocks[0].grid = testing::perturbed_box(n);
  blocks[0].motion = c.motion;
  blocks[0].boundaries = testing::all_round(BcKind::farfield, n);
  initialise_block(blocks[0], w_inf, gam);
  Numerics num;
  num.scheme = scheme;
  num.flux.gamma = gam;
  StepControls ctl;
  ctl.dt = dt;
  ctl.newton = 2;
  ctl.inner = 4;
  StepState st;
  PhaseTimes times;
  BlockHalos halos;  // one block, no interfaces
  for (int s = 0; s < steps; ++s) {
    const StepOutcome o = advance_step(blocks, halos, num, c.integ, ctl, w_inf, st, times);
    EXPECT_FALSE(o.failed);
  }
  return max_deviation(blocks[0], to_conserved(w_inf, gam));
}

// Round-off of O(1) fluxes summed over six faces, accumulated over a few steps: 1e-13 leaves a factor
// of a few hundred over machine epsilon; a GCL error (grid fluxes not closing) is of the order of the
// grid speed times the metric non-closure, ~1e-3 here, and fails by ten orders.
constexpr double tol = 1e-13;

TEST(FreeStream, StaticPerturbedGrid) {
  EXPECT_LT(run_free_stream({GridMotion{}, Integrator::backward_euler}, 5, Scheme::roe), tol);
  // A Steger-Warming residual under the first-order A+- operator is only conditionally stable (A+- is
  // not the derivative of the split flux, so round-off grows at CFL ~ 2): small steps for it.
  EXPECT_LT(run_free_stream({GridMotion{}, Integrator::backward_euler}, 5, Scheme::steger_warming, 0.02),
            tol);
}

TEST(FreeStream, TranslatingGrid) {
  GridMotion m;
  m.velocity = {-0.5, 0.2, 0.1};
  EXPECT_LT(run_free_stream({m, Integrator::bdf2}, 5, Scheme::roe), tol);
}

TEST(FreeStream, RotatingAboutAnObliqueAxis) {
  GridMotion m;
  m.omega = 0.7 * normalized(Vec3{1.0, 2.0, -1.5});
  m.point = {0.4, 0.3, -0.2};
  m.velocity = {0.2, 0.0, -0.1};
  EXPECT_LT(run_free_stream({m, Integrator::bdf2}, 5, Scheme::roe), tol);
  EXPECT_LT(run_free_stream({m, Integrator::backward_euler}, 5, Scheme::steger_warming, 0.02), tol);
}

TEST(GridMotion, FaceMomentClosesOverACellAndMatchesTheAreaVector) {
  const grid::StructuredBlock b = testing::perturbed_box({3, 3, 3}, 0.15);
  // Sum over the six outward faces of cell (1,1,1) of M must vanish (closed surface: integral of x x n).
  auto v = [&](int i, int j, int k) { return b.vertex(i, j, k); };
  const Vec3 mi0 = face_moment(v(1, 1, 1), v(1, 2, 1), v(1, 2, 2), v(1, 1, 2));
  const Vec3 mi1 = face_moment(v(2, 1, 1), v(2, 2, 1), v(2, 2, 2), v(2, 1, 2));
  const Vec3 mj0 = face_moment(v(1, 1, 1), v(1, 1, 2), v(2, 1, 2), v(2, 1, 1));
  const Vec3 mj1 = face_moment(v(1, 2, 1), v(1, 2, 2), v(2, 2, 2), v(2, 2, 1));
  const Vec3 mk0 = face_moment(v(1, 1, 1), v(2, 1, 1), v(2, 2, 1), v(1, 2, 1));
  const Vec3 mk1 = face_moment(v(1, 1, 2), v(2, 1, 2), v(2, 2, 2), v(1, 2, 2));
  const Vec3 sum = (mi1 - mi0) + (mj1 - mj0) + (mk1 - mk0);
  const double scale = norm(mi0) + norm(mj0) + norm(mk0);
  EXPECT_LT(norm(sum), 1e-14 * (1.0 + scale));
  // And a translation x -> x + c changes M by c x S (so the grid flux of a uniform rotation is frame-free).
  const Vec3 c{0.3, -0.7, 1.1};
  const Vec3 moved = face_moment(v(1, 1, 1) + c, v(1, 2, 1) + c, v(1, 2, 2) + c, v(1, 1, 2) + c);
  const Vec3 s = 0.5 * cross(v(1, 2, 2) - v(1, 1, 1), v(1, 1, 2) - v(1, 2, 1));
  const Vec3 diff = moved - mi0 - cross(c, s);
  EXPECT_LT(norm(diff), 1e-14);
}

TEST(Determinism, OneAndTwoThreadsAgreeBitForBit) {
  const std::array<int, 3> n{9, 8, 6};
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.05, gam);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    std::vector<FlowBlock> blocks(1);
    blocks[0].grid = testing::perturbed_box(n);
    blocks[0].boundaries = testing::all_round(BcKind::farfield, n);
    blocks[0].boundaries[2].kind = BcKind::tangent_wall;  // a wall makes the flow non-uniform
    initialise_block(blocks[0], w_inf, gam);
    Numerics num;
    num.flux.gamma = gam;
    StepControls ctl;
    ctl.cfl = 3.0;
    ctl.inner = 3;
    StepState st;
    PhaseTimes times;
    BlockHalos halos;  // one block, no interfaces
    for (int s = 0; s < 4; ++s) advance_step(blocks, halos, num, Integrator::steady, ctl, w_inf, st, times);
    return blocks[0].q.storage();
  };
  const LargeVector<double> a = run(1), b = run(2);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t m = 0; m < a.size(); ++m) ASSERT_EQ(a[m], b[m]) << m;
}

}  // namespace
}  // namespace freeflight::flow
