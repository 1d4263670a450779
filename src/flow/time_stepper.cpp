#include "flow/time_stepper.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "flow/gas.hpp"

namespace freeflight::flow {

namespace {

class Stopwatch {
 public:
  explicit Stopwatch(double& acc) : m_acc(acc), m_t0(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { m_acc += std::chrono::duration<double>(std::chrono::steady_clock::now() - m_t0).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& m_acc;
  std::chrono::steady_clock::time_point m_t0;
};

std::vector<ResidualSums> sums_of(const std::vector<FlowBlock>& blocks) {
  std::vector<ResidualSums> sums;
  sums.reserve(blocks.size());
  for (const FlowBlock& fb : blocks) sums.push_back(residual_sums(fb));
  return sums;
}

// The non-dimensional free stream has p = 1 / gamma (gas.hpp): a Numerics gamma other than the one the
// free stream was made with would mix two gases in one run.
void check_one_gamma(const Numerics& num, const Vec5& freestream) {
  if (!(std::abs(freestream[p_p] * num.flux.gamma - 1.0) <= 1e-12))
    throw std::invalid_argument(fmt::format(
        "the numerics' gamma {} is not the free stream's (p_inf = {} means gamma = {}): a run has one gamma",
        num.flux.gamma, freestream[p_p], 1.0 / freestream[p_p]));
}

}  // namespace

std::array<double, 5> l2_of(const std::vector<ResidualSums>& sums) {
  std::array<double, 5> l2{0, 0, 0, 0, 0};
  std::int64_t cells = 0;
  for (const ResidualSums& s : sums) {  // block order fixed: a deterministic reduction
    for (int c = 0; c < 5; ++c) l2[c] += s.sum_sq[c];
    cells += s.cells;
  }
  for (int c = 0; c < 5; ++c) l2[c] = cells > 0 ? std::sqrt(l2[c] / double(cells)) : 0.0;
  return l2;
}

StepControls controls_at(const StepControls& base, const std::vector<ScheduleEntry>& schedule, long step) {
  StepControls c = base;
  for (const ScheduleEntry& e : schedule) {
    if (e.at_step > step) continue;
    if (e.dt) c.dt = *e.dt;
    if (e.cfl) c.cfl = *e.cfl;
    if (e.newton) c.newton = *e.newton;
    if (e.inner) c.inner = *e.inner;
    if (e.inner_tolerance) c.inner_tolerance = *e.inner_tolerance;
  }
  return c;
}

std::array<double, 5> evaluate_residual(std::vector<FlowBlock>& blocks, const Numerics& num,
                                        const Vec5& freestream) {
  check_one_gamma(num, freestream);
  for (FlowBlock& fb : blocks) {
    compute_primitives(fb, num.flux.gamma);
    apply_boundaries(fb, freestream, num.flux.gamma);
    compute_residual(fb, num);
  }
  return l2_of(sums_of(blocks));
}

StepOutcome advance_step(std::vector<FlowBlock>& blocks, const Numerics& num, Integrator integ,
                         const StepControls& ctl, const Vec5& freestream, StepState& state,
                         PhaseTimes& times) {
  check_one_gamma(num, freestream);
  const double gamma = num.flux.gamma;
  const bool unsteady = integ != Integrator::steady;
  const TimeCoefficients tc =
      time_coefficients(integ, state.have_previous, state.have_previous ? ctl.dt / state.dt_previous : 1.0);
  const double t_new = unsteady ? state.time + ctl.dt : state.time;
  StepOutcome out;

  {
    Stopwatch sw(times.motion);
    for (FlowBlock& fb : blocks) {
      if (integ == Integrator::bdf2) fb.q_nm1 = fb.q_n;
      fb.q_n = fb.q;
      if (unsteady && fb.motion.rotates())
        update_grid_motion(fb.motion, t_new, fb.vertices0, fb.grid, fb.metrics, fb.gflux, fb.grid_velocity);
    }
  }

  for (int m = 0; m < ctl.newton; ++m) {
    for (FlowBlock& fb : blocks) {
      {
        Stopwatch sw(times.bcs);
        compute_primitives(fb, gamma);
        apply_boundaries(fb, freestream, gamma);
      }
      {
        Stopwatch sw(times.residual);
        compute_residual(fb, num);
        compute_time_steps(fb, gamma, unsteady ? 0.0 : ctl.cfl, ctl.dt);
        compute_rhs(fb, tc, unsteady || m > 0);
      }
    }
    if (m == 0) {
      out.block_sums = sums_of(blocks);
      out.l2 = l2_of(out.block_sums);
    }
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      FlowBlock& fb = blocks[b];
      {
        Stopwatch sw(times.jacobians);
        assemble_implicit(fb, gamma, unsteady ? tc.c0 : 1.0);
      }
      {
        Stopwatch sw(times.sweeps);
        out.sweeps_last = sgs_solve(fb, ctl.inner, ctl.inner_tolerance, num.smoother).sweeps;
      }
      {
        Stopwatch sw(times.update);
        const BadCell bad = apply_update(fb, gamma);
        if (bad.found && !out.failed) {
          out.failed = true;
          out.block = int(b);
          out.bad = bad;
        }
      }
      times.cell_iterations += fb.grid.cell_count();
    }
    ++times.sub_iterations;
    if (out.failed) return out;
  }
  state.time = t_new;
  state.steps_done += 1;
  if (integ == Integrator::bdf2) state.have_previous = true;
  if (unsteady) state.dt_previous = ctl.dt;
  return out;
}

}  // namespace freeflight::flow
