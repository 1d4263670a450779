#pragma once
// The phases of one implicit time step over this rank's blocks (DESIGN.md "The time step in phases"),
// for a caller that acts between them (coupling moves grids, changes loads between Newton
// sub-iterations). advance_step and evaluate_residual (time_stepper.hpp) are these phases composed:
//
//   begin_step                       time levels; every grid to its pose of the step's time
//   for each Newton sub-iteration m  (newton_sub_iteration does all of these)
//     update_primitives              W of every block's interior from Q
//     fill_ghosts                    physical conditions of every block, then block-to-block halos;
//                                    with an overset fill (flow/overset_fill.hpp): then the receivers
//                                    from their donors, the physical conditions and the halos again
//     compute_residuals              R of every block (these two overlapped: fill_ghosts_and_residuals)
//     form_rhs                       local time steps and -G
//     assemble_implicit_operators    face Jacobians and diagonal inverses (with an OperatorReuse: only
//                                    the blocks whose operator may not be reused, operator_reuse.hpp)
//     solve_newton                   symmetric sweeps of every block, dQ exchanged between sweeps
//     apply_updates                  Q += dQ, the first bad cell
//     [set_grid_poses]               the caller's new poses, when motion is sub-iterated
//   end_step                         the step's time and levels into StepState
//
// Every block sweeps with its neighbours' dQ of the last exchange (Jacobi across blocks, Gauss-Seidel
// inside): the result depends neither on the block order nor on which rank owns which block.

#include <span>
#include <vector>

#include "flow/flow_block.hpp"
#include "flow/grid_motion.hpp"
#include "flow/halo_plan.hpp"
#include "flow/overset_fill.hpp"
#include "flow/solver.hpp"
#include "flow/time_stepper.hpp"

namespace freeflight::flow {

// What begin_step fixes for the whole step.
struct StepPlan {
  Integrator integ = Integrator::steady;
  StepControls ctl;
  TimeCoefficients tc;
  bool unsteady = false;
  double t_new = 0.0;  // the time the step reaches
};

// Shifts the time levels (q_nm1 <- q_n for BDF2, q_n <- q), then puts every block at its pose of t_new
// (set_grid_pose, block_pose.hpp): poses[b] for blocks[b], or, when `poses` is empty and the step is
// unsteady, each block's legacy motion at t_new (pose_of(fb.motion, t_new)). Throws std::invalid_argument
// when `poses` is neither empty nor one per block.
StepPlan begin_step(std::vector<FlowBlock>& blocks, std::span<const GridPose> poses, Integrator integ,
                    const StepControls& ctl, const StepState& state, PhaseTimes& times);

// poses[b] for blocks[b] (one per block, else std::invalid_argument): vertices, metrics and grid speeds.
// May be called after any Newton sub-iteration (motion sub-iterated with the loads): only the geometry
// and grid speeds change; Q and the time levels Q^n, Q^{n-1} stay as they are (rigid motion keeps every
// cell volume), and the next sub-iteration's residual uses the new poses.
void set_grid_poses(std::vector<FlowBlock>& blocks, std::span<const GridPose> poses, PhaseTimes& times);

void update_primitives(std::vector<FlowBlock>& blocks, double gamma, PhaseTimes& times);
// Collective when `halos` or `overset` has peers. Physical conditions of every block, then the halos of W.
// With `overset` (non-null on every rank or on none; it may be empty here): then the overset fill (its
// receivers' Q and W from donors whose ghosts are now filled, orphans from their neighbours), then the
// physical conditions and halos once more, since a receiver may lie next to a physical boundary or
// under another block's ghosts. Without it the result is the plain one, bit for bit.
void fill_ghosts(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Vec5& freestream, double gamma,
                 PhaseTimes& times, OversetFill* overset = nullptr);
// Collective as fill_ghosts. The ghosts that the tangent-wall faces' fluxes read (compute_wall_face_fluxes)
// as fill_ghosts leaves them, bit for bit, and the receivers as it fills them; other ghosts may be left
// from before the overset fill (the second pass runs only over the blocks with a wall, without halos,
// unless some block is one cell thick across a wall). For the loads (evaluate_wall_fluxes): whatever
// reads a ghost next (a sub-iteration's fill_ghosts, an output's evaluate_residual) refills them all.
void fill_wall_ghosts(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Vec5& freestream, double gamma,
                      PhaseTimes& times, OversetFill* overset = nullptr);
void compute_residuals(std::vector<FlowBlock>& blocks, const Numerics& num, PhaseTimes& times);
// fill_ghosts then compute_residuals, bit for bit, with the halo messages in flight while the faces
// that read no ghost are computed (post, compute the interior, finish, then the faces near the ghosts).
// Without remote peers, or with `overset` (correctness first: no overlap), it is the two phases one
// after the other.
void fill_ghosts_and_residuals(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Vec5& freestream,
                               const Numerics& num, PhaseTimes& times, OversetFill* overset = nullptr);
// Time steps and the right-hand side of Newton sub-iteration m (0-based).
void form_rhs(std::vector<FlowBlock>& blocks, const StepPlan& step, double gamma, int m, PhaseTimes& times);
void assemble_implicit_operators(std::vector<FlowBlock>& blocks, const StepPlan& step, double gamma,
                                 PhaseTimes& times);
// The operators of sub-iteration m as step.ctl.reuse and `reuse`'s memory decide, block by block
// (operator_reuse.hpp): the blocks that must build do, the others keep theirs. Needs form_rhs done (the
// stall rule's norm is that of -G). Counts builds and reuses in `times`.
void assemble_or_reuse_operators(std::vector<FlowBlock>& blocks, const StepPlan& step, double gamma, int m,
                                 OperatorReuse& reuse, PhaseTimes& times);
// Collective when `halos` has peers. Up to `max_sweeps` symmetric sweeps from dQ = 0; a block stops
// sweeping once a sweep changes its dQ by less than `tolerance` times its first sweep's (tolerance <= 0:
// never), and the solve ends when every block (of every rank) has stopped. Returns the sweeps run.
int solve_newton(std::vector<FlowBlock>& blocks, BlockHalos& halos, Smoother smoother, int max_sweeps,
                 double tolerance, PhaseTimes& times);
// Q += dQ in every block; the first bad cell in block order goes into `out` (if none is there yet).
// With `update_limit` > 0 each cell's update is scaled as apply_update (solver.hpp) says; the cells scaled
// are counted in times.limited_updates.
void apply_updates(std::vector<FlowBlock>& blocks, double gamma, StepOutcome& out, PhaseTimes& times,
                   double update_limit = 0.0);

// One Newton sub-iteration m of the step: primitives to update. At m == 0 the residual norms go into
// `out`. Returns false when an update was bad (out.failed). `overset`: as in fill_ghosts. `reuse`: the
// run's operator memory (assemble_or_reuse_operators; a bad update invalidates it, so that a redone step
// builds afresh); null, or step.ctl.reuse.rebuild_every == 1: every block builds (the reference path).
bool newton_sub_iteration(std::vector<FlowBlock>& blocks, BlockHalos& halos, const Numerics& num,
                          const StepPlan& step, const Vec5& freestream, int m, StepOutcome& out,
                          PhaseTimes& times, OversetFill* overset = nullptr, OperatorReuse* reuse = nullptr);

// The step is done: its time, count and levels into `state`.
void end_step(const StepPlan& step, StepState& state);

}  // namespace freeflight::flow
