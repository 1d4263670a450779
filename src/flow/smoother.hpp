#pragma once
// The smoother of the implicit system (thesis eq. 23): symmetric Gauss-Seidel sweeps over one block's
// 7-point block stencil, dQ of the neighbours taken from the latest values. Ghost dQ are read as they
// stand: zero next to physical conditions (whose dependence on the boundary cell is on the diagonal,
// solver.cpp ghost_diagonal_terms), the neighbour block's dQ at block-to-block interfaces once the caller
// has exchanged them between sweeps (time_stepper.cpp).
//
// The orderings (chosen in the deck, [numerics] smoother):
//  - lexicographic: one thread, i fastest, then back: the reference;
//  - (others: see the enum) use the threads of the rank.

#include <span>

#include "core/enum_names.hpp"
#include "flow/flow_block.hpp"

namespace freeflight::flow {

enum class Smoother { lexicographic };
inline constexpr EnumName<Smoother> smoother_names[] = {{Smoother::lexicographic, "lexicographic"}};
constexpr std::span<const EnumName<Smoother>> enum_names(Smoother) { return smoother_names; }

// dQ = 0 everywhere, ghosts included.
void zero_dq(FlowBlock& fb);

// One symmetric sweep (forward, then backward) over the active interior cells; returns the sum of the
// squared changes of dQ it made.
double symmetric_sweep(FlowBlock& fb, Smoother smoother);

struct SweepResult {
  int sweeps = 0;
  double first_change = 0.0;  // L2 of dQ after the first symmetric sweep
  double last_change = 0.0;   // L2 of the change made by the last sweep
};
// Up to `max_sweeps` symmetric sweeps of one block on its own from dQ = 0, stopping when a sweep changes
// dQ by less than `tolerance` times the first sweep's dQ (tolerance <= 0: always max_sweeps).
SweepResult sgs_solve(FlowBlock& fb, int max_sweeps, double tolerance,
                      Smoother smoother = Smoother::lexicographic);

}  // namespace freeflight::flow
