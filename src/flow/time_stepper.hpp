#pragma once
// One implicit time step over all blocks of a case: grid motion to t^{n+1}, then Newton sub-iterations,
// each a residual, an implicit operator and symmetric Gauss-Seidel sweeps (thesis eq. 18-23), in the
// phases of step_phases.hpp. The step
// controls change at given steps by a schedule (Beggar's apply_at_iter, thesis Appendix B.3).

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "flow/flow_block.hpp"
#include "flow/grid_motion.hpp"
#include "flow/halo_plan.hpp"
#include "flow/operator_reuse.hpp"
#include "flow/solver.hpp"

namespace freeflight::flow {

class OversetFill;  // flow/overset_fill.hpp

struct StepControls {
  double dt = 1.0;               // non-dimensional time step (unsteady)
  double cfl = 5.0;              // local time steps in steady runs
  int newton = 1;                // Newton sub-iterations per step
  int inner = 10;                // symmetric Gauss-Seidel sweeps per Newton sub-iteration, at most
  double inner_tolerance = 0.0;  // stop sweeping once a sweep changes dQ by less than this fraction
  // Dual time stepping (unsteady runs): a pseudo-time term V / dtau, dtau the local time step at this CFL,
  // added to the implicit operator's diagonal, so that each Newton sub-iteration is a damped step in
  // pseudo time; the sub-iterations converge to the same BDF answer (the right-hand side is unchanged),
  // but a sub-iteration can no longer jump far from a poor start (an impulsive start's expansion behind a
  // flat base). 0: off, the plain Newton sub-iterations.
  double pseudo_cfl = 0.0;
  // Update limiting: the largest fraction of a cell's density or pressure one Newton update may take away
  // (0 < f < 1), the update scaled down in that cell until it does not; 0: every update whole. A
  // sub-iteration's update is a Newton step, not the answer: where a cell's linear solve overshoots (an
  // impulsive start, a strong expansion around a flat base) the scaled step keeps the state physical and
  // the next sub-iterations go on converging to the same answer. A step control, so that a schedule entry
  // can turn it on from a step on (a restart past trouble) as it can the time step.
  double update_limit = 0.0;
  // How long an implicit operator may serve (flow/operator_reuse.hpp; deck [numerics]). It acts only with
  // an OperatorReuse memory (advance_step's `reuse`); without one every sub-iteration builds.
  OperatorReusePolicy reuse;
};

// At the start of step `at_step` (1-based, as Beggar counts), the given controls replace the current ones.
struct ScheduleEntry {
  long at_step = 1;
  std::optional<double> dt, cfl, inner_tolerance;
  std::optional<int> newton, inner;
  std::optional<double> pseudo_cfl, update_limit;
};

// The controls in force at 1-based step `step`: `base` with every entry at_step <= step applied in order.
StepControls controls_at(const StepControls& base, const std::vector<ScheduleEntry>& schedule, long step);

// Wall time spent per phase, seconds. `exchange` is the block-to-block halo share (W and dQ, local copies
// and messages), `bcs` the physical conditions alone, `overset` the overset fill (stencils, its messages).
struct PhaseTimes {
  double motion = 0, bcs = 0, residual = 0, jacobians = 0, sweeps = 0, update = 0, exchange = 0;
  double overset = 0;
  long sub_iterations = 0;   // Newton sub-iterations done (all steps)
  long cell_iterations = 0;  // cells x sub-iterations
  long limited_updates = 0;  // cell updates scaled by the update limit (Numerics::update_limit)
  long operator_builds = 0;  // block operators assembled (blocks x sub-iterations that built)
  long operator_reuses = 0;  // block operators reused from an earlier sub-iteration (operator_reuse.hpp)
};

struct StepOutcome {
  std::array<double, 5> l2{0, 0, 0, 0,
                           0};           // L2 over all cells of R/V per equation, at the first sub-iteration
  std::vector<ResidualSums> block_sums;  // per block, the sums behind l2 (for reductions over ranks)
  bool failed = false;
  int block = 0;
  BadCell bad;
  int sweeps_last = 0;  // symmetric sweeps of the last sub-iteration's solve
};

struct StepState {
  long steps_done = 0;         // completed steps
  double time = 0.0;           // non-dimensional time at the end of the completed steps
  bool have_previous = false;  // q_nm1 holds a real level (BDF2 after its first step)
  double dt_previous = 0.0;    // the time step of the last completed step (variable-step BDF2)
  double cfl = 0.0;            // the automatic CFL control's CFL for the next step (steady; 0: not started)
};

// Advances every block of this rank by one step with `ctl` (the phases of step_phases.hpp composed);
// on success updates `state`. `poses`: one per block, each block's pose at the step's new time, or empty
// for each block's legacy motion (begin_step). On failure the blocks hold the failed update (the caller
// restores the last good checkpoint or stops). `halos` is the W / dQ plan of these blocks (HaloKind::cells);
// collective when it has peers. block_sums, block and the first bad cell are per local block, in local order.
// `overset`: the overset fill of these blocks, non-null on every rank or on none (step_phases.hpp
// fill_ghosts); without it the step is the plain one, bit for bit.
// `reuse`: the memory of the blocks' implicit operators (one object for the run, these blocks, every
// step), which lets ctl.reuse skip assemblies (operator_reuse.hpp); null: every sub-iteration builds.
StepOutcome advance_step(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Numerics& num,
                         Integrator integ, const StepControls& ctl, const Vec5& freestream, StepState& state,
                         PhaseTimes& times, std::span<const GridPose> poses = {},
                         OversetFill* overset = nullptr, OperatorReuse* reuse = nullptr);

// The L2 norm per equation of R/V over all cells of these blocks' sums, added in the order given.
std::array<double, 5> l2_of(const std::vector<ResidualSums>& sums);

// Ghost-filled primitives and the residual of the current Q, with no update (output, first norms, tests):
// the same phases as a step's first sub-iteration. The L2 is of these blocks only (a rank's share).
std::array<double, 5> evaluate_residual(std::vector<FlowBlock>& blocks, BlockHalos& halos,
                                        const Numerics& num, const Vec5& freestream,
                                        OversetFill* overset = nullptr);

// evaluate_residual's primitives, and its ghosts where a wall face reads them (fill_wall_ghosts), with the
// numerical fluxes of the tangent-wall faces alone (compute_wall_face_fluxes), for the wall-flux loads of
// the current Q: those faces' fluxes and the receivers are evaluate_residual's bit for bit; the residual,
// the other faces' fluxes and the ghosts no wall face reads may be left as they were.
void evaluate_wall_fluxes(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Numerics& num,
                          const Vec5& freestream, OversetFill* overset = nullptr);

}  // namespace freeflight::flow
