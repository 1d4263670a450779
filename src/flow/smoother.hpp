#pragma once
// The smoother of the implicit system (thesis eq. 23): symmetric Gauss-Seidel sweeps over one block's
// 7-point block stencil, dQ of the neighbours taken from the latest values. Ghost dQ are read as they
// stand: zero next to physical conditions (whose dependence on the boundary cell is on the diagonal,
// solver.cpp ghost_diagonal_terms), the neighbour block's dQ at block-to-block interfaces once the caller
// has exchanged them between sweeps (time_stepper.cpp).
//
// The orderings (chosen in the deck, [numerics] smoother):
//  - lexicographic: one thread, i fastest, then back: the reference;
//  - wavefront (hyperplane): whole i-lines relaxed in parallel along the diagonals of the (j, k) plane of
//    lines, pipelined: each thread owns a range of k and walks j, starting row j once its predecessor
//    has finished row j (smoother.cpp), so a thread waits only for its neighbour, never at a barrier of
//    all. Every cell sees exactly the neighbour values it sees in the lexicographic sweep, so dQ and
//    the returned change are bit for bit those of lexicographic whatever the thread count. On a grid
//    thin in k (one cell across), a cost model picks other axes (e.g. single cells as lines, rows along
//    j, slabs along i for 100 x 25 x 1); on one thread, or where nothing beats it, it is the lexicographic
//    sweep;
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

// dQ = 0 wherever a sweep reads it: the interior cells and their first ghost layer across every face
// the sweep takes (not a planar block's span ghosts). The sweep reads one neighbour each way, and nothing
// reads the second ghost layer's dQ; zeroing only these is five times less on a grid one cell thick.
void zero_dq(FlowBlock& fb);

// One symmetric sweep (forward, then backward) over the active interior cells, on the threads of
// OpenMP's later loops (flow/thread_count.hpp) for wavefront and red_black; returns the sum of the
// squared changes of dQ it made.
double symmetric_sweep(FlowBlock& fb, Smoother smoother);

// How a wavefront sweep runs: lines along `line`, grouped in rows along `row` and slabs along `slab`
// (three different axes, 0 i, 1 j, 2 k); each thread owns a range of slabs (smoother.cpp). line < 0:
// the lexicographic sweep.
struct WavefrontPlan {
  int line = -1, row = -1, slab = -1;
};

// The plan symmetric_sweep's wavefront uses for a block of `cells` on `threads` threads: the cheapest by
// a cost model (the last thread's work and start delay, a wait per row), lexicographic where none beats
// it (one thread; grids too small for the waits to pay).
WavefrontPlan wavefront_plan(std::array<int, 3> cells, int threads);

// The wavefront sweep with the given plan whatever it costs (for tests and the benchmark), on the
// threads of OpenMP's later loops. Returns what symmetric_sweep returns.
double wavefront_sweep(FlowBlock& fb, const WavefrontPlan& plan);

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
