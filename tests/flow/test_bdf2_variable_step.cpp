// Variable-step BDF2: after the schedule changes dt the derivative must use the step ratio
// r = dt_n / dt_{n-1}; fixed-step coefficients are wrong by the factor (1.5 - 0.5 dt_{n-1} / dt_n) at that
// step, which leaves a first-order error in a run that halves and later doubles dt.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "flow/gas.hpp"
#include "flow/time_stepper.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

// The coefficients reproduce dQ/dt exactly for Q quadratic in time, whatever the ratio.
TEST(Bdf2VariableStep, CoefficientsAreExactForAQuadratic) {
  const auto q = [](double t) { return 0.3 - 1.7 * t + 2.9 * t * t; };
  const auto dqdt = [](double t) { return -1.7 + 5.8 * t; };
  for (const double r : {0.5, 1.0, 2.0, 0.3}) {
    const double h_prev = 0.2, h = r * h_prev, t = 1.1;
    const TimeCoefficients c = time_coefficients(Integrator::bdf2, true, r);
    const double approx = (c.c0 * q(t + h) - c.c1 * q(t) + c.c2 * q(t - h_prev)) / h;
    EXPECT_NEAR(approx, dqdt(t + h), 1e-12) << "ratio " << r;  // a few flops of O(10) values
    EXPECT_NEAR(c.c0 - c.c1 + c.c2, 0.0, 1e-15) << "a constant has no derivative";
  }
  const TimeCoefficients equal = time_coefficients(Integrator::bdf2, true, 1.0);
  EXPECT_EQ(equal.c0, 1.5);
  EXPECT_EQ(equal.c1, 2.0);
  EXPECT_EQ(equal.c2, 0.5);
}

// An entropy wave (density sine, uniform velocity and pressure) on a periodic 1-D row of cells: the
// semi-discrete system is a smooth ODE in time, so its time error is measured against the same grid
// integrated with a tiny step, free of any spatial error.
std::vector<FlowBlock> wave_row(int n) {
  std::vector<FlowBlock> blocks(1);
  FlowBlock& fb = blocks[0];
  fb.grid = grid::StructuredBlock("row", 0, {n, 1, 1}, "test");
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= n; ++i) fb.grid.set_vertex(i, j, k, {double(i) / n, 0.1 * j, 0.1 * k});
  grid::extrapolate_ghost_vertices(fb.grid);
  const Vec5 w_inf{1.0, 0.5, 0.0, 0.0, 1.0 / gam};
  initialise_block(fb, w_inf, gam);
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) / n;
    put5(fb.q, i, 0, 0,
         to_conserved({1.0 + 0.2 * std::sin(2 * std::numbers::pi * x), 0.5, 0.0, 0.0, 1.0 / gam}, gam));
  }
  return blocks;
}

// Periodic in every direction: three self-interfaces (the row is one cell wide in j and k, so its second
// ghost layer there resolves through the interface twice).
BlockHalos row_halos(int n) {
  const std::array<int, 3> cells[1] = {{n, 1, 1}};
  std::vector<grid::BlockInterface> faces;
  const Vec3 period[3] = {{1.0, 0.0, 0.0}, {0.0, 0.1, 0.0}, {0.0, 0.0, 0.1}};
  for (int d = 0; d < 3; ++d)
    for (const grid::BlockInterface& f : periodic_interfaces(0, cells[0], d, period[d])) faces.push_back(f);
  return BlockHalos(build_halo_plan(HaloKind::cells, cells, faces,
                                    parallel::distribute_blocks(std::vector<std::int64_t>{n}, 1, 0)));
}

// Runs to t_end = 0.5 with a schedule that halves and doubles the step: dt = h up to t = 0.125, h/2 up
// to 0.25, h up to 0.375, 2h to the end. Returns the density row. (With fixed coefficients a halving
// h -> h/2 shifts the solution by about +h/4 dQ/dt and a doubling h/2 -> h by -h/4 dQ/dt; for a wave
// that only translates these two would cancel, the last doubling h -> 2h keeps the error O(h).)
std::vector<double> run_schedule(double h, bool change_steps, double pseudo_cfl = 0.0, int newton = 4) {
  std::vector<FlowBlock> blocks = wave_row(32);
  Numerics num;
  num.limiter = Limiter::first_order;
  num.flux.gamma = gam;
  const Vec5 w_inf{1.0, 0.5, 0.0, 0.0, 1.0 / gam};
  StepControls ctl;
  ctl.newton = newton;  // converged sub-iterations: the iteration error stays far below the time error
  ctl.inner = 10;
  ctl.pseudo_cfl = pseudo_cfl;
  StepState st;
  PhaseTimes times;
  BlockHalos halos = row_halos(32);
  const auto steps_of = [&](double length, double dt) { return long(std::lround(length / dt)); };
  const std::vector<std::pair<long, double>> segments =
      change_steps ? std::vector<std::pair<long, double>>{{steps_of(0.125, h), h},
                                                          {steps_of(0.125, h / 2), h / 2},
                                                          {steps_of(0.125, h), h},
                                                          {steps_of(0.125, 2 * h), 2 * h}}
                   : std::vector<std::pair<long, double>>{{steps_of(0.5, h), h}};
  for (const auto& [count, dt] : segments)
    for (long s = 0; s < count; ++s) {
      ctl.dt = dt;
      EXPECT_FALSE(advance_step(blocks, halos, num, Integrator::bdf2, ctl, w_inf, st, times).failed);
    }
  EXPECT_NEAR(st.time, 0.5, 1e-12);
  std::vector<double> rho;
  for (int i = 0; i < 32; ++i) rho.push_back(blocks[0].q(i, 0, 0, 0));
  return rho;
}

double l2_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / double(a.size()));
}

// Observed order 2 on the halving-and-doubling schedule. With the fixed-step coefficients the changes
// leave an O(h) error (measured: orders 0.87 and 0.98; variable-step 1.81 and 1.91), so the bound 1.8 fails.
// The reference (uniform dt = 1/800) has an error ~ (1/800)^2 / (1/64)^2 = 0.6 % of the finest run's.
TEST(Bdf2VariableStep, SecondOrderAcrossHalvingAndDoublingTheStep) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);  // 32 cells: thread start-up would be all the cost
  const std::vector<double> ref = run_schedule(1.0 / 800, false);
  const double e1 = l2_difference(run_schedule(1.0 / 16, true), ref);
  const double e2 = l2_difference(run_schedule(1.0 / 32, true), ref);
  const double e3 = l2_difference(run_schedule(1.0 / 64, true), ref);
  omp_set_num_threads(threads);
  const double p12 = std::log2(e1 / e2), p23 = std::log2(e2 / e3);
  std::printf("time errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", e1, e2, e3, p12, p23);
  EXPECT_GT(p23, 1.8);
  EXPECT_LT(p23, 2.3);
  EXPECT_GT(p12, 1.7);
}

// Dual time stepping changes the path of the sub-iterations, not their answer: converged (80 sub-
// iterations; measured 2.7e-16 between 40 and 80 without the term, 7.6e-9 with it at a pseudo-time CFL
// of 2, whose damping slows the contraction), steps with the term land on the plain BDF2 solution
// (measured 1.3e-15), while 2 sub-iterations leave a visible iteration error (8e-2: the term acts).
TEST(DualTimeStepping, ConvergedSubIterationsGiveTheBdfAnswer) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::vector<double> plain = run_schedule(1.0 / 16, false, 0.0, 80);
  const std::vector<double> dual = run_schedule(1.0 / 16, false, 2.0, 80);
  const std::vector<double> rough = run_schedule(1.0 / 16, false, 2.0, 2);
  omp_set_num_threads(threads);
  EXPECT_LT(l2_difference(plain, dual), 1e-12);
  EXPECT_GT(l2_difference(plain, rough), 1e-3);
}

// Update limiting scales a cell's update until its density and pressure keep (1 - f) of their values;
// updates that keep them are whole, and 0 turns it off.
TEST(UpdateLimit, ScalesOnlyTheUpdatesThatTakeTooMuch) {
  std::vector<FlowBlock> blocks = wave_row(4);
  FlowBlock& fb = blocks[0];
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 5; ++c) fb.dq(i, 0, 0, c) = 0.0;
  const Vec5 q0 = get5(fb.q, 0, 0, 0), q1 = get5(fb.q, 1, 0, 0);
  fb.dq(0, 0, 0, 0) = -0.9 * q0[0];  // takes 90 % of the density: halved once to 45 % under f = 0.5
  fb.dq(1, 0, 0, 0) = -0.1 * q1[0];  // 10 % of the density (and its share of pressure): whole
  long limited = 0;
  const BadCell bad = apply_update(fb, gam, 0.5, &limited);
  EXPECT_FALSE(bad.found);
  EXPECT_EQ(limited, 1);
  EXPECT_DOUBLE_EQ(fb.q(0, 0, 0, 0), q0[0] + 0.5 * (-0.9 * q0[0]));
  EXPECT_DOUBLE_EQ(fb.q(1, 0, 0, 0), q1[0] - 0.1 * q1[0]);
  // Off: the same update empties the cell and is reported.
  std::vector<FlowBlock> again = wave_row(4);
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 5; ++c) again[0].dq(i, 0, 0, c) = 0.0;
  again[0].dq(0, 0, 0, 0) = -1.1 * q0[0];
  EXPECT_TRUE(apply_update(again[0], gam).found);
}

}  // namespace
}  // namespace freeflight::flow
