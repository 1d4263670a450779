#include "flow/time_stepper.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

#include "flow/gas.hpp"
#include "flow/planar.hpp"
#include "flow/step_phases.hpp"

namespace freeflight::flow {

namespace {

std::vector<ResidualSums> sums_of(const std::vector<FlowBlock>& blocks) {
  std::vector<ResidualSums> sums;
  sums.reserve(blocks.size());
  for (const FlowBlock& fb : blocks) sums.push_back(residual_sums(fb));
  return sums;
}

// The far field need not be the reference state: a free flight through the 1976 atmosphere hands the
// air at the store's altitude over the release air (rho and p other than 1 and 1 / gamma). One gamma per
// run is the run's to keep (coupling::FlowRunner takes the numerics' gamma from the free stream's); here
// a gamma never set (NaN) and a far field no gas can have are refused.
void check_far_field(const Numerics& num, const Vec5& far) {
  if (!(num.flux.gamma > 1.0 && std::isfinite(num.flux.gamma)))
    throw std::invalid_argument(
        fmt::format("the numerics' gamma {} is not a gas's (set it to the free stream's)", num.flux.gamma));
  if (!(far[p_rho] > 0.0 && far[p_p] > 0.0 && std::isfinite(far[p_rho]) && std::isfinite(far[p_p]) &&
        std::isfinite(far[1]) && std::isfinite(far[2]) && std::isfinite(far[3])))
    throw std::invalid_argument(
        fmt::format("the far field (rho {}, u {}, v {}, w {}, p {}) is not a gas state", far[0], far[1],
                    far[2], far[3], far[4]));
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
    if (e.pseudo_cfl) c.pseudo_cfl = *e.pseudo_cfl;
    if (e.update_limit) c.update_limit = *e.update_limit;
  }
  return c;
}

std::array<double, 5> evaluate_residual(std::vector<FlowBlock>& blocks, BlockHalos& halos,
                                        const Numerics& num, const Vec5& freestream, OversetFill* overset) {
  check_far_field(num, freestream);
  PhaseTimes unused;
  refresh_spans(blocks, num, freestream);
  update_primitives(blocks, num.flux.gamma, unused);
  fill_ghosts_and_residuals(blocks, halos, freestream, num, unused, overset);
  return l2_of(sums_of(blocks));
}

void evaluate_wall_fluxes(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Numerics& num,
                          const Vec5& freestream, OversetFill* overset) {
  check_far_field(num, freestream);
  PhaseTimes unused;
  refresh_spans(blocks, num, freestream);
  update_primitives(blocks, num.flux.gamma, unused);
  fill_wall_ghosts(blocks, halos, freestream, num.flux.gamma, unused, overset);
  for (FlowBlock& fb : blocks) compute_wall_face_fluxes(fb, num);
}

StepOutcome advance_step(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Numerics& num,
                         Integrator integ, const StepControls& ctl, const Vec5& freestream, StepState& state,
                         PhaseTimes& times, std::span<const GridPose> poses, OversetFill* overset,
                         OperatorReuse* reuse) {
  check_far_field(num, freestream);
  const StepPlan step = begin_step(blocks, poses, integ, ctl, state, times);
  StepOutcome out;
  for (int m = 0; m < ctl.newton; ++m)
    if (!newton_sub_iteration(blocks, halos, num, step, freestream, m, out, times, overset, reuse))
      return out;
  end_step(step, state);
  return out;
}

}  // namespace freeflight::flow
