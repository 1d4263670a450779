#pragma once
// When a Newton sub-iteration may reuse the implicit operator (face Jacobians A+-, diagonal inverses) that
// an earlier sub-iteration built, instead of assembling it again (about 40 % of a sub-iteration).
//
// The operator is only the preconditioner of the Newton iteration: the right-hand side -G is exact, so an
// older operator changes the convergence rate, not the converged answer. The policy (deck [numerics]
// operator_rebuild_every, operator_rebuild_on_stall) says how old it may be; the rules below say when it
// must be rebuilt whatever the policy says, because an old one is not an operator of this system at all.
//
// The memory is per block, and every input of a block's decision is that block's own (its iblank, its
// residual) or the step's (c0, dt, pseudo_cfl): the decision is the same whichever rank owns the block and
// needs no message, so 1 and 2 ranks stay bit for bit with reuse on.
//
// A block builds when
//   - it has no operator yet: the first sub-iteration of a run, after a restart (the memory is not in the
//     checkpoints: a restarted run rebuilds at its first sub-iteration, and equals an uninterrupted run bit
//     for bit when it restarts at one of that run's rebuild points), after a failed sub-iteration (the
//     redone step starts from Q^n at a cut CFL: invalidate);
//   - its iblank changed since the build (an overset assembly of a moving case: a hole that became a field
//     cell has no valid diagonal block);
//   - an unsteady step's c0 (BDF2: 1 at the first step, then 3/2 or the variable-step value), dt, or
//     pseudo_cfl differs from the build's: the diagonal c0 V/dt + V/dtau is part of the system;
//   - `rebuild_every` sub-iterations (counted across steps) have used it;
//   - the stall rule (`rebuild_on_stall` r > 0): this sub-iteration's residual norm is above r times the
//     last comparable one: at the first sub-iteration of a steady step, the norm of R against the previous
//     step's first; at a later sub-iteration m > 0 (steady or unsteady), the norm of -G against
//     sub-iteration m - 1's of the same step (the first sub-iteration of an unsteady step has a new G and
//     no comparison).
// What does not force a build (documented choices: a weaker preconditioner, the same answer):
//   - a steady run's CFL changing (schedule, automatic control): the old operator carries the old local
//     dt on its diagonal;
//   - grid motion (poses set by begin_step or between sub-iterations): the old operator has the old face
//     normals and grid speeds; a step turns them by omega dt, a small rotation of the preconditioner.
//     A moving case that needs the exact operator keeps operator_rebuild_every = 1.

#include <cstdint>
#include <span>
#include <vector>

#include "flow/flow_block.hpp"

namespace freeflight::flow {

// Deck [numerics]; the defaults are the path that rebuilds at every sub-iteration.
struct OperatorReusePolicy {
  int rebuild_every = 1;          // >= 1: an operator serves this many sub-iterations at most
  double rebuild_on_stall = 0.0;  // r > 0: rebuild early when the residual norm did not drop below r times
                                  // the last comparable one (0: no stall rule)
  bool reuses() const { return rebuild_every > 1; }
};

// What a block's operator depends on besides the state it was linearised at.
struct OperatorInputs {
  bool unsteady = false;
  double c0 = 1.0;             // unsteady only (a steady operator has c0 = 1)
  double dt = 0.0;             // unsteady only
  double pseudo_cfl = 0.0;     // unsteady only
  std::uint64_t blanking = 0;  // blanking_signature of the block's iblank
  bool operator==(const OperatorInputs&) const = default;
};

// Why a block builds its operator (or does not: reuse).
enum class BuildReason { reuse, first, invalidated, blanking, coefficients, every, stall };

// A signature of the block's interior iblank (FNV-1a over its values): equal iblanks, equal signatures.
std::uint64_t blanking_signature(const FlowBlock& fb);

// The sum of squares of the right-hand side -G over the block's interior cells (inactive cells hold 0):
// the stall rule's residual norm, squared.
double rhs_norm_squared(const FlowBlock& fb);

class OperatorReuse {
 public:
  // The decision for block `b` (of `blocks` blocks, all calls with the same count) at sub-iteration `m`
  // of its step, from its inputs and the squared residual norm of this sub-iteration (`norm2`: R's for a
  // steady m == 0, -G's otherwise; ignored without a stall rule). Records the decision: a build resets
  // the age and takes `inputs`, a reuse ages the operator.
  BuildReason decide(std::size_t b, std::size_t blocks, const OperatorReusePolicy& policy, int m,
                     const OperatorInputs& inputs, double norm2);
  // Every block rebuilds at its next decision (a failed sub-iteration, a restore of the blocks' Q).
  void invalidate();

  long builds() const { return m_builds; }  // block operators built (sum over blocks)
  long reuses() const { return m_reuses; }  // block operators reused

 private:
  struct Block {
    bool valid = false;
    bool built_once = false;
    OperatorInputs inputs;
    int age = 0;               // sub-iterations served by the current operator
    double step_norm2 = -1.0;  // the norm of the last first sub-iteration (< 0: none)
    double prev_norm2 = -1.0;  // the norm of the last sub-iteration (< 0: none)
    int prev_m = -1;           // that sub-iteration's m
  };
  std::vector<Block> m_blocks;
  long m_builds = 0, m_reuses = 0;
};

}  // namespace freeflight::flow
