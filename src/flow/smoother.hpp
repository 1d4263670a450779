#pragma once
// The smoother of the implicit system (thesis eq. 23): symmetric Gauss-Seidel sweeps over one block's
// 7-point block stencil, dQ of the neighbours taken from the latest values. Ghost dQ are read as they
// stand: zero next to physical conditions (whose dependence on the boundary cell is on the diagonal,
// solver.cpp ghost_diagonal_terms), the neighbour block's dQ at block-to-block interfaces once the caller
// has exchanged them between sweeps (time_stepper.cpp).
//
// The orderings (chosen in the deck, [numerics] smoother):
//  - lexicographic: one thread, i fastest, then back: the reference;
//  - wavefront (hyperplane): whole lines relaxed in parallel, diagonal by diagonal (forward: diagonals
//    ascending, cells along a line ascending; backward: all reversed). Every cell sees exactly the
//    neighbour values it sees in the lexicographic sweep, so dQ and the returned change are bit for bit
//    those of lexicographic whatever the thread count. Lines run along i, diagonals j + k = const; on a
//    grid too thin in j or k for that to give every thread work (e.g. one cell across in k), the lines
//    run along the direction that a cost model of work and barriers picks (e.g. single cells on
//    i + j diagonals). On one thread, or where no choice gives two lines to any diagonal, it is the
//    lexicographic sweep;
//  - red_black (multicolour): cells coloured by the parity of i + j + k; forward red then black,
//    backward black then red, each colour in parallel over i-lines. Independent of the thread count,
//    but its own iteration: it converges like lexicographic to the same solution of the linear system,
//    at a different rate per sweep (about 3/4 of lexicographic's work per sweep: the backward black
//    pass repeats the forward one with the same inputs, so it is skipped). Colours are by the block's
//    own indices, so a block split into pieces at odd offsets colours differently.
//
// The change a sweep returns is summed per i-line, then the lines in a fixed order, so it does not
// depend on the thread count either.

#include <span>

#include "core/enum_names.hpp"
#include "flow/flow_block.hpp"

namespace freeflight::flow {

enum class Smoother { lexicographic, wavefront, red_black };
inline constexpr EnumName<Smoother> smoother_names[] = {{Smoother::lexicographic, "lexicographic"},
                                                        {Smoother::wavefront, "wavefront"},
                                                        {Smoother::red_black, "red_black"}};
constexpr std::span<const EnumName<Smoother>> enum_names(Smoother) { return smoother_names; }

// dQ = 0 everywhere, ghosts included.
void zero_dq(FlowBlock& fb);

// One symmetric sweep (forward, then backward) over the active interior cells, on the threads of
// OpenMP's later loops (flow/thread_count.hpp) for wavefront and red_black; returns the sum of the
// squared changes of dQ it made.
double symmetric_sweep(FlowBlock& fb, Smoother smoother);

// The direction (0 i, 1 j, 2 k) along which symmetric_sweep's wavefront runs its lines for a block of
// `cells` on `threads` threads: the cheapest by a cost model (each diagonal's slowest thread, a barrier
// per diagonal), or -1 for the lexicographic sweep where none beats it (one thread; grids too small or
// thin for the barriers to pay).
int wavefront_line_axis(std::array<int, 3> cells, int threads);

// The wavefront sweep with lines along `line_axis` (0, 1, 2; -1: lexicographic) whatever it costs: for
// tests and the benchmark. Returns what symmetric_sweep returns.
double wavefront_sweep(FlowBlock& fb, int line_axis);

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
