#include "flow/step_phases.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "flow/block_pose.hpp"
#include "flow/planar.hpp"

#include "parallel/mpi_env.hpp"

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

template <class Member>
std::vector<ArrayView<double>> views_of(std::vector<FlowBlock>& blocks, Member member) {
  std::vector<ArrayView<double>> v;
  v.reserve(blocks.size());
  for (FlowBlock& fb : blocks) v.push_back((fb.*member).view());
  return v;
}

void check_pose_count(const std::vector<FlowBlock>& blocks, std::span<const GridPose> poses) {
  if (poses.size() != blocks.size())
    throw std::invalid_argument(
        fmt::format("{} grid poses for {} blocks: one pose per block", poses.size(), blocks.size()));
}

}  // namespace

StepPlan begin_step(std::vector<FlowBlock>& blocks, std::span<const GridPose> poses, Integrator integ,
                    const StepControls& ctl, const StepState& state, PhaseTimes& times) {
  if (!poses.empty()) check_pose_count(blocks, poses);
  StepPlan p;
  p.integ = integ;
  p.ctl = ctl;
  p.unsteady = integ != Integrator::steady;
  p.tc =
      time_coefficients(integ, state.have_previous, state.have_previous ? ctl.dt / state.dt_previous : 1.0);
  p.t_new = p.unsteady ? state.time + ctl.dt : state.time;
  {
    // The levels are the flow's, moving or not: timed with the update, and the oldest level's storage
    // is reused for the newest (a swap, not a second copy).
    Stopwatch sw(times.update);
    for (FlowBlock& fb : blocks) {
      if (integ == Integrator::bdf2) std::swap(fb.q_nm1, fb.q_n);
      fb.q_n = fb.q;
    }
  }
  Stopwatch sw(times.motion);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    FlowBlock& fb = blocks[b];
    if (!poses.empty())
      set_grid_pose(fb, poses[b]);
    else if (p.unsteady)
      set_grid_pose(fb, pose_of(fb.motion, p.t_new));
  }
  return p;
}

void set_grid_poses(std::vector<FlowBlock>& blocks, std::span<const GridPose> poses, PhaseTimes& times) {
  check_pose_count(blocks, poses);
  Stopwatch sw(times.motion);
  for (std::size_t b = 0; b < blocks.size(); ++b) set_grid_pose(blocks[b], poses[b]);
}

void update_primitives(std::vector<FlowBlock>& blocks, double gamma, PhaseTimes& times) {
  Stopwatch sw(times.bcs);
  for (FlowBlock& fb : blocks) compute_primitives(fb, gamma);
}

namespace {

void conditions_and_halos(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Vec5& freestream,
                          double gamma, PhaseTimes& times) {
  {
    Stopwatch sw(times.bcs);
    for (FlowBlock& fb : blocks) apply_boundaries(fb, freestream, gamma);
  }
  Stopwatch sw(times.exchange);
  halos.exchange(views_of(blocks, &FlowBlock::w), halo_tag_w);
}

// The first pass of the ghosts, then the overset fill; false when there is no fill (and so nothing more
// to do).
bool conditions_halos_and_fill(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Vec5& freestream,
                               double gamma, PhaseTimes& times, OversetFill* overset) {
  conditions_and_halos(blocks, halos, freestream, gamma, times);
  if (overset == nullptr) return false;
  Stopwatch sw(times.overset);
  overset->fill(blocks, gamma);
  return true;
}

}  // namespace

void fill_ghosts(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Vec5& freestream, double gamma,
                 PhaseTimes& times, OversetFill* overset) {
  if (conditions_halos_and_fill(blocks, halos, freestream, gamma, times, overset))
    conditions_and_halos(blocks, halos, freestream, gamma, times);
}

namespace {

bool has_wall(const FlowBlock& fb) {
  return std::any_of(fb.boundaries.begin(), fb.boundaries.end(),
                     [](const BoundaryRegion& r) { return r.kind == BcKind::tangent_wall; });
}

// A wall face's flux reads the two cells inside it; with one cell across, the second is the opposite
// side's ghost, which may be a halo's.
bool thin_across_a_wall(const FlowBlock& fb) {
  const auto n = fb.cells();
  return std::any_of(fb.boundaries.begin(), fb.boundaries.end(), [&](const BoundaryRegion& r) {
    return r.kind == BcKind::tangent_wall && n[std::size_t(side_dir(r.side))] < 2;
  });
}

}  // namespace

void fill_wall_ghosts(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Vec5& freestream, double gamma,
                      PhaseTimes& times, OversetFill* overset) {
  if (!conditions_halos_and_fill(blocks, halos, freestream, gamma, times, overset)) return;
  // Collective: every rank takes the same path (the halos are an exchange).
  if (parallel::any(std::any_of(blocks.begin(), blocks.end(), thin_across_a_wall))) {
    conditions_and_halos(blocks, halos, freestream, gamma, times);
    return;
  }
  // The second pass where a wall face reads it: the conditions of the blocks with a wall, in their
  // order, so that a wall ghost mirrors the receivers just filled. No halo reaches a wall face's cells.
  Stopwatch sw(times.bcs);
  for (FlowBlock& fb : blocks)
    if (has_wall(fb)) apply_boundaries(fb, freestream, gamma);
}

void compute_residuals(std::vector<FlowBlock>& blocks, const Numerics& num, PhaseTimes& times) {
  Stopwatch sw(times.residual);
  for (FlowBlock& fb : blocks) compute_residual(fb, num);
}

void fill_ghosts_and_residuals(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Vec5& freestream,
                               const Numerics& num, PhaseTimes& times, OversetFill* overset) {
  const double gamma = num.flux.gamma;
  // Nothing travels: one loop per direction is faster (~5 % on 64^3). With an overset fill, no overlap.
  if (halos.plan().peers.empty() || overset != nullptr) {
    fill_ghosts(blocks, halos, freestream, gamma, times, overset);
    compute_residuals(blocks, num, times);
    return;
  }
  {
    Stopwatch sw(times.bcs);
    for (FlowBlock& fb : blocks) apply_boundaries(fb, freestream, gamma);
  }
  const std::vector<ArrayView<double>> w = views_of(blocks, &FlowBlock::w);
  {
    Stopwatch sw(times.exchange);
    halos.start(w, halo_tag_w);
  }
  {
    Stopwatch sw(times.residual);
    for (FlowBlock& fb : blocks) compute_face_fluxes(fb, num, FaceBand::interior);
  }
  {
    Stopwatch sw(times.exchange);
    halos.finish(w);
  }
  Stopwatch sw(times.residual);
  for (FlowBlock& fb : blocks) {
    compute_face_fluxes(fb, num, FaceBand::near_ghosts);
    sum_face_fluxes(fb);
  }
}

void form_rhs(std::vector<FlowBlock>& blocks, const StepPlan& step, double gamma, int m, PhaseTimes& times) {
  Stopwatch sw(times.residual);
  for (FlowBlock& fb : blocks) {
    compute_time_steps(fb, gamma, step.unsteady ? 0.0 : step.ctl.cfl, step.ctl.dt);
    compute_rhs(fb, step.tc, step.unsteady || m > 0);
  }
}

void assemble_implicit_operators(std::vector<FlowBlock>& blocks, const StepPlan& step, double gamma,
                                 PhaseTimes& times) {
  Stopwatch sw(times.jacobians);
  for (FlowBlock& fb : blocks)
    assemble_implicit(fb, gamma, step.unsteady ? step.tc.c0 : 1.0, step.unsteady ? step.ctl.pseudo_cfl : 0.0);
  times.operator_builds += long(blocks.size());
}

void assemble_or_reuse_operators(std::vector<FlowBlock>& blocks, const StepPlan& step, double gamma, int m,
                                 OperatorReuse& reuse, PhaseTimes& times) {
  Stopwatch sw(times.jacobians);
  const OperatorReusePolicy& policy = step.ctl.reuse;
  const double c0 = step.unsteady ? step.tc.c0 : 1.0;
  const double pseudo_cfl = step.unsteady ? step.ctl.pseudo_cfl : 0.0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    FlowBlock& fb = blocks[b];
    OperatorInputs in;
    in.unsteady = step.unsteady;
    if (step.unsteady) {
      in.c0 = c0;
      in.dt = step.ctl.dt;
      in.pseudo_cfl = pseudo_cfl;
    }
    in.blanking = blanking_signature(fb);
    const double norm2 = policy.rebuild_on_stall > 0.0 ? rhs_norm_squared(fb) : 0.0;
    if (reuse.decide(b, blocks.size(), policy, m, in, norm2) == BuildReason::reuse) {
      ++times.operator_reuses;
      continue;
    }
    assemble_implicit(fb, gamma, c0, pseudo_cfl);
    ++times.operator_builds;
  }
}

int solve_newton(std::vector<FlowBlock>& blocks, BlockHalos& halos, Smoother smoother, int max_sweeps,
                 double tolerance, PhaseTimes& times) {
  const std::vector<ArrayView<double>> dq = views_of(blocks, &FlowBlock::dq);
  std::vector<double> first(blocks.size(), 0.0);
  std::vector<char> done(blocks.size(), 0);
  {
    Stopwatch sw(times.sweeps);
    for (FlowBlock& fb : blocks) zero_dq(fb);
  }
  int sweeps = 0;
  for (int s = 0; s < max_sweeps; ++s) {
    if (s > 0) {  // the neighbours' dQ of the last sweep into the interface ghosts (zero before the first)
      Stopwatch sw(times.exchange);
      halos.exchange(dq, halo_tag_dq);
    }
    bool all_done = true;
    {
      Stopwatch sw(times.sweeps);
      for (std::size_t b = 0; b < blocks.size(); ++b) {
        if (done[b]) continue;
        const double change = std::sqrt(symmetric_sweep(blocks[b], smoother));
        if (s == 0) first[b] = change;
        if (tolerance > 0.0 && s > 0 && change <= tolerance * first[b]) done[b] = 1;
        all_done = all_done && done[b];
      }
    }
    sweeps = s + 1;
    // Every rank must run the same exchanges: the solve ends when the blocks of every rank are done.
    if (halos.plan().ranks > 1) all_done = !parallel::any(!all_done);
    if (all_done) break;
  }
  return sweeps;
}

void apply_updates(std::vector<FlowBlock>& blocks, double gamma, StepOutcome& out, PhaseTimes& times,
                   double update_limit) {
  Stopwatch sw(times.update);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const BadCell bad = apply_update(blocks[b], gamma, update_limit, &times.limited_updates);
    if (bad.found && !out.failed) {
      out.failed = true;
      out.block = int(b);
      out.bad = bad;
    }
    times.cell_iterations += blocks[b].grid.cell_count();
  }
}

bool newton_sub_iteration(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Numerics& num,
                          const StepPlan& step, const Vec5& freestream, int m, StepOutcome& out,
                          PhaseTimes& times, OversetFill* overset, OperatorReuse* reuse) {
  const double gamma = num.flux.gamma;
  refresh_spans(blocks, num, freestream);
  update_primitives(blocks, gamma, times);
  fill_ghosts_and_residuals(blocks, halos, freestream, num, times, overset);
  if (m == 0) {
    out.block_sums.clear();
    for (const FlowBlock& fb : blocks) out.block_sums.push_back(residual_sums(fb));
    out.l2 = l2_of(out.block_sums);
  }
  form_rhs(blocks, step, gamma, m, times);
  if (reuse != nullptr && step.ctl.reuse.reuses())
    assemble_or_reuse_operators(blocks, step, gamma, m, *reuse, times);
  else
    assemble_implicit_operators(blocks, step, gamma, times);
  out.sweeps_last =
      solve_newton(blocks, halos, num.smoother, step.ctl.inner, step.ctl.inner_tolerance, times);
  apply_updates(blocks, gamma, out, times, step.ctl.update_limit);
  ++times.sub_iterations;
  // The step is redone from Q^n (or the run stops): no operator of the failed state may serve it.
  if (out.failed && reuse != nullptr) reuse->invalidate();
  return !out.failed;
}

void end_step(const StepPlan& step, StepState& state) {
  state.time = step.t_new;
  state.steps_done += 1;
  if (step.integ == Integrator::bdf2) state.have_previous = true;
  if (step.unsteady) state.dt_previous = step.ctl.dt;
}

}  // namespace freeflight::flow
