// The thread-parallel orderings of the symmetric Gauss-Seidel sweep (flow/smoother.hpp) against the
// lexicographic reference, on a block assembled as the flow solver assembles it: wavefront equal bit for
// bit (dQ and the returned change) on any thread count and line direction, red_black independent of
// the thread count and converging to the same solution of the linear system.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "flow/gas.hpp"
#include "flow/smoother.hpp"
#include "flow/solver.hpp"
#include "flow/thread_count.hpp"
#include "flow_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

// Restores the thread count of OpenMP's later loops when a test ends.
class ScopedThreads {
 public:
  ScopedThreads() : m_saved(thread_count()) {}
  ~ScopedThreads() { use_threads(m_saved); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int m_saved;
};

// A perturbed, non-orthogonal box, far field all round, a smooth O(10 %) perturbation of a Mach 0.8
// stream, a few hole cells, and the implicit system of a steady step at CFL 20 assembled on it.
FlowBlock assembled_block(std::array<int, 3> n) {
  FlowBlock fb;
  fb.grid = testing::perturbed_box(n);
  fb.boundaries = testing::all_round(BcKind::farfield, n);
  const Vec5 w_inf = freestream_primitive(0.8, 0.05, 0.03, gam);
  initialise_block(fb, w_inf, gam);
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    const Vec3 x = fb.metrics.centroid(i, j, k);
    const double bump = 0.1 * std::sin(5.0 * x.x) * std::cos(3.0 * x.y) * std::cos(4.0 * x.z);
    Vec5 w = w_inf;
    w[p_rho] *= 1.0 + bump;
    w[p_u] += 0.5 * bump;
    w[p_v] -= 0.3 * bump;
    w[p_p] *= 1.0 + 1.4 * bump;
    put5(fb.q, i, j, k, to_conserved(w, gam));
  });
  if (n[0] > 4 && n[1] > 4) {  // a hole: never relaxed, its dQ stays as it stands
    fb.grid.iblank()(n[0] / 2, n[1] / 2, n[2] / 2) = grid::iblank_hole;
    fb.grid.iblank()(n[0] / 2 + 1, n[1] / 2, n[2] / 2) = grid::iblank_hole;
  }
  Numerics num;
  num.flux.gamma = gam;
  const TimeCoefficients tc = time_coefficients(Integrator::steady, false, 1.0);
  compute_primitives(fb, gam);
  apply_boundaries(fb, w_inf, gam);
  compute_residual(fb, num);
  compute_time_steps(fb, gam, 20.0, 0.0);
  compute_rhs(fb, tc, false);
  assemble_implicit(fb, gam, tc.c0);
  return fb;
}

// Ghost dQ as an interface exchange leaves them (non-zero), interior dQ zero.
void set_ghost_dq(FlowBlock& fb) {
  zero_dq(fb);
  const auto n = fb.cells();
  for_each_index(fb.dq.layout().with_ghosts(), [&](int i, int j, int k) {
    if (fb.grid.cell_box().contains(i, j, k)) return;
    for (int c = 0; c < 5; ++c)
      fb.dq(i, j, k, c) = 1e-3 * std::sin(0.7 * i + 1.3 * j + 2.1 * k + c) / (1 + n[0]);
  });
}

bool bitwise_equal(const GhostedArray<double>& a, const GhostedArray<double>& b) {
  return a.storage().size() == b.storage().size() &&
         std::memcmp(a.storage().data(), b.storage().data(), a.storage().size() * sizeof(double)) == 0;
}

bool bitwise_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double max_abs_difference(const GhostedArray<double>& a, const GhostedArray<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.storage().size(); ++i)
    m = std::max(m, std::abs(a.storage()[i] - b.storage()[i]));
  return m;
}

double max_abs(const GhostedArray<double>& a) {
  double m = 0.0;
  for (double v : a.storage()) m = std::max(m, std::abs(v));
  return m;
}

// Three sweeps from the ghost values of set_ghost_dq; the changes they returned.
std::array<double, 3> three_sweeps(FlowBlock& fb, const WavefrontPlan& plan) {
  set_ghost_dq(fb);
  std::array<double, 3> ch{};
  for (double& c : ch) c = wavefront_sweep(fb, plan);
  return ch;
}

std::string name(const WavefrontPlan& p) {
  return "lines " + std::to_string(p.line) + " rows " + std::to_string(p.row) + " slabs " +
         std::to_string(p.slab);
}

class WavefrontOnShape : public ::testing::TestWithParam<std::array<int, 3>> {};

TEST_P(WavefrontOnShape, EqualsLexicographicBitForBitOnAnyThreadCountAndPlan) {
  const ScopedThreads restore;
  FlowBlock reference = assembled_block(GetParam());
  use_threads(1);
  const std::array<double, 3> ref_change = three_sweeps(reference, WavefrontPlan{});
  ASSERT_GT(max_abs(reference.dq), 0.0);
  for (int threads : {1, 2, 3}) {
    use_threads(threads);
    for (const WavefrontPlan& plan :
         {WavefrontPlan{0, 1, 2}, WavefrontPlan{0, 2, 1}, WavefrontPlan{1, 0, 2}, WavefrontPlan{1, 2, 0},
          WavefrontPlan{2, 0, 1}, WavefrontPlan{2, 1, 0}}) {
      FlowBlock fb = assembled_block(GetParam());
      const std::array<double, 3> change = three_sweeps(fb, plan);
      EXPECT_TRUE(bitwise_equal(fb.dq, reference.dq)) << threads << " threads, " << name(plan);
      for (int s = 0; s < 3; ++s)
        EXPECT_TRUE(bitwise_equal(change[s], ref_change[s])) << threads << " threads, " << name(plan);
    }
    // And as symmetric_sweep picks it, through sgs_solve (which starts from dQ = 0).
    FlowBlock fb = assembled_block(GetParam());
    FlowBlock lex = assembled_block(GetParam());
    const SweepResult a = sgs_solve(fb, 5, 0.0, Smoother::wavefront);
    const SweepResult b = sgs_solve(lex, 5, 0.0, Smoother::lexicographic);
    EXPECT_TRUE(bitwise_equal(fb.dq, lex.dq)) << threads << " threads";
    EXPECT_TRUE(bitwise_equal(a.last_change, b.last_change));
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, WavefrontOnShape,
                         ::testing::Values(std::array<int, 3>{13, 11, 9}, std::array<int, 3>{17, 9, 1},
                                           std::array<int, 3>{5, 12, 2}, std::array<int, 3>{1, 7, 6}));

bool same(const WavefrontPlan& a, const WavefrontPlan& b) {
  return a.line == b.line && a.row == b.row && a.slab == b.slab;
}

TEST(WavefrontPlan, ILinesOnACubeOneThreadIsLexicographicThinGridsUseOtherAxes) {
  EXPECT_TRUE(same(wavefront_plan({64, 64, 64}, 1), WavefrontPlan{}));
  EXPECT_EQ(wavefront_plan({64, 64, 64}, 2).line, 0);
  EXPECT_EQ(wavefront_plan({199, 50, 2}, 2).line, 0);  // slabs along k, one plane per thread
  // One cell across in k: single cells as lines, rows along j, slabs along i.
  EXPECT_TRUE(same(wavefront_plan({100, 25, 1}, 2), WavefrontPlan{2, 1, 0}));
  EXPECT_TRUE(same(wavefront_plan({2, 2, 1}, 2), WavefrontPlan{}));  // too small for the waits to pay
}

TEST(RedBlack, IndependentOfTheThreadCount) {
  const ScopedThreads restore;
  const std::array<int, 3> n{13, 11, 9};
  use_threads(1);
  FlowBlock one = assembled_block(n);
  set_ghost_dq(one);
  std::array<double, 3> ch1{};
  for (double& c : ch1) c = symmetric_sweep(one, Smoother::red_black);
  for (int threads : {2, 3}) {
    use_threads(threads);
    FlowBlock fb = assembled_block(n);
    set_ghost_dq(fb);
    for (int s = 0; s < 3; ++s) EXPECT_TRUE(bitwise_equal(symmetric_sweep(fb, Smoother::red_black), ch1[s]));
    EXPECT_TRUE(bitwise_equal(fb.dq, one.dq)) << threads << " threads";
  }
  // It is an ordering of its own, not the lexicographic one.
  FlowBlock lex = assembled_block(n);
  set_ghost_dq(lex);
  for (int s = 0; s < 3; ++s) symmetric_sweep(lex, Smoother::lexicographic);
  EXPECT_GT(max_abs_difference(lex.dq, one.dq), 1e-6 * max_abs(lex.dq));
}

// Both iterations converge to the solution x of the same linear system A x = b (Jacobians in single
// precision, the same for both). Swept until a sweep changes dQ by 1e-13 of the first sweep's dQ: with
// a contraction rate rho per sweep the remaining error is below change * rho / (1 - rho), a few 1e-13
// of |dQ| for the rates seen here (rho < 0.5), plus rounding of the fixed point (~1e-15 relative); so
// the two agree to 1e-11 of max |dQ|, while after one sweep they differ by O(1) (0.6 of max |dQ| here).
TEST(RedBlack, ConvergesToTheLexicographicSolution) {
  const ScopedThreads restore;
  const std::array<int, 3> n{13, 11, 9};
  use_threads(2);
  FlowBlock lex = assembled_block(n);
  FlowBlock rb = assembled_block(n);
  const SweepResult a = sgs_solve(lex, 400, 1e-13, Smoother::lexicographic);
  const SweepResult b = sgs_solve(rb, 400, 1e-13, Smoother::red_black);
  EXPECT_LT(a.sweeps, 400);
  EXPECT_LT(b.sweeps, 400);
  EXPECT_LT(max_abs_difference(lex.dq, rb.dq), 1e-11 * max_abs(lex.dq))
      << "sweeps " << a.sweeps << " lexicographic, " << b.sweeps << " red_black";
  FlowBlock lex1 = assembled_block(n);
  FlowBlock rb1 = assembled_block(n);
  sgs_solve(lex1, 1, 0.0, Smoother::lexicographic);
  sgs_solve(rb1, 1, 0.0, Smoother::red_black);
  std::printf(
      "sweeps to 1e-13: lexicographic %d, red_black %d; after one sweep they differ by %.3g of max |dQ|\n",
      a.sweeps, b.sweeps, max_abs_difference(lex1.dq, rb1.dq) / max_abs(lex.dq));
}

TEST(SmootherNames, EveryOrderingHasItsDeckName) {
  EXPECT_EQ(name_of(Smoother::lexicographic), "lexicographic");
  EXPECT_EQ(name_of(Smoother::wavefront), "wavefront");
  EXPECT_EQ(name_of(Smoother::red_black), "red_black");
  EXPECT_EQ(value_named<Smoother>("red_black"), Smoother::red_black);
}

}  // namespace
}  // namespace freeflight::flow
