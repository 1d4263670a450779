#include "flow/smoother.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "grid/structured_block.hpp"

namespace freeflight::flow {

namespace {

constexpr std::array<int, 3> unit(int d) { return {d == 0 ? 1 : 0, d == 1 ? 1 : 0, d == 2 ? 1 : 0}; }

// The implicit operator and the vectors of one block's sweep as plain arrays (a kernel's view: no
// FlowBlock inside the loops). Cell arrays (rhs, dQ, iblank, the inverted diagonal) share one layout;
// direction d's face blocks have the face layout of d.
struct SweepViews {
  const double* rhs = nullptr;
  double* dq = nullptr;
  const int* iblank = nullptr;
  const Block5f* diag = nullptr;
  std::array<const Block5f*, 3> jp{}, jm{};  // A+(W_L), A-(W_R) per face of direction d
  ArrayLayout cells;                         // of rhs, dQ, iblank
  ArrayLayout diag_cells;                    // of diag (no ghosts)
  std::array<ArrayLayout, 3> faces;          // of direction d's blocks (no ghosts)
  std::array<std::int64_t, 3> step{};        // cell offset of the neighbour along d
  std::int64_t cs = 0;                       // component stride of rhs, dQ
  bool span_faces = true;                    // false in a planar block: no k-face products (planar.hpp)

  explicit SweepViews(FlowBlock& fb)
      : rhs(fb.rhs.storage().data()),
        dq(fb.dq.storage().data()),
        iblank(fb.grid.iblank().storage().data()),
        diag(fb.diag.data()),
        cells(fb.dq.layout()),
        diag_cells(fb.diag_cells),
        cs(fb.dq.layout().stride_comp()),
        span_faces(fb.span == Span::three_d) {
    const ArrayLayout& il = fb.grid.iblank().layout();
    if (il.n != cells.n || il.ghosts != cells.ghosts || fb.rhs.layout().n != cells.n)
      throw std::logic_error("symmetric_sweep: the block's cell arrays do not share one layout");
    if (diag_cells.n != cells.n || fb.diag.size() != std::size_t(diag_cells.total()))
      throw std::logic_error("symmetric_sweep: the block's operator is not sized for its cells");
    for (int d = 0; d < 3; ++d) {
      jp[d] = fb.jac_plus[d].data();
      jm[d] = fb.jac_minus[d].data();
      faces[d] = fb.jac_faces[d];
    }
    step = {1, cells.stride_j(), cells.stride_k()};
  }
  std::array<int, 3> n() const { return cells.n; }
  bool active(int i, int j, int k) const { return iblank[cells.offset(i, j, k)] == grid::iblank_active; }
};

inline Vec5 load5(const double* p, std::int64_t cs) { return {p[0], p[cs], p[2 * cs], p[3 * cs], p[4 * cs]}; }

// Where one i-line's entries start: the cell arrays' and the diagonal blocks' offsets of cell (0, j, k),
// and per direction d the face blocks' offsets of the cell's low face (0, j, k) and high face (0, j, k) +
// e_d; along the line every one of them advances by 1 per cell (i is contiguous in every layout).
struct LineOffsets {
  std::int64_t cell = 0, diag = 0;
  std::array<std::int64_t, 3> lo{}, hi{};
};
inline LineOffsets line_offsets(const SweepViews& v, int j, int k) {
  LineOffsets o;
  o.cell = v.cells.offset(0, j, k);
  o.diag = v.diag_cells.offset(0, j, k);
  for (int d = 0; d < 3; ++d) {
    const auto e = unit(d);
    o.lo[d] = v.faces[d].offset(0, j, k);
    o.hi[d] = v.faces[d].offset(e[0], j + e[1], k + e[2]);
  }
  return o;
}

// One Gauss-Seidel update of cell i of the line from the latest neighbour values; returns |change|^2.
inline double relax_cell(const SweepViews& v, const LineOffsets& lo, int i) {
  const std::int64_t oc = lo.cell + i;
  Vec5 r = load5(v.rhs + oc, v.cs);
  const auto neighbours = [&](int d) {
    r = r + mul(v.jp[d][lo.lo[d] + i], load5(v.dq + oc - v.step[d], v.cs));
    r = r - mul(v.jm[d][lo.hi[d] + i], load5(v.dq + oc + v.step[d], v.cs));
  };
  neighbours(0);
  neighbours(1);
  // A planar block's span neighbours are its mirror ghosts, whose dQ is zero: their products add nothing.
  if (v.span_faces) neighbours(2);
  const Vec5 x = mul(v.diag[lo.diag + i], r);
  double ch = 0.0;
  double* out = v.dq + oc;
  for (int c = 0; c < 5; ++c) {
    const double dlt = x[c] - out[c * v.cs];
    ch += dlt * dlt;
    out[c * v.cs] = x[c];
  }
  return ch;
}
inline double relax_cell(const SweepViews& v, int i, int j, int k) {
  return relax_cell(v, line_offsets(v, j, k), i);
}

// The i-line (j, k) relaxed with i ascending (forward) or descending (backward); the sum of its
// changes in that order. Every ordering sums a sweep's change line by line through these, so the
// totals agree bit for bit where the dQ do.
inline double relax_line_forward(const SweepViews& v, int ni, int j, int k) {
  const LineOffsets lo = line_offsets(v, j, k);
  const int* ib = v.iblank + lo.cell;
  double s = 0.0;
  for (int i = 0; i < ni; ++i)
    if (ib[i] == grid::iblank_active) s += relax_cell(v, lo, i);
  return s;
}
inline double relax_line_backward(const SweepViews& v, int ni, int j, int k) {
  const LineOffsets lo = line_offsets(v, j, k);
  const int* ib = v.iblank + lo.cell;
  double s = 0.0;
  for (int i = ni - 1; i >= 0; --i)
    if (ib[i] == grid::iblank_active) s += relax_cell(v, lo, i);
  return s;
}

double lexicographic_sweep(const SweepViews& v) {
  const auto n = v.n();
  double change = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j) change += relax_line_forward(v, n[0], j, k);
  for (int k = n[2] - 1; k >= 0; --k)
    for (int j = n[1] - 1; j >= 0; --j) change += relax_line_backward(v, n[0], j, k);
  return change;
}

// Partial sums of one sweep, kept between calls so that a sweep allocates only when a block is larger
// than any this thread swept before. Sweeps are called from outside parallel regions.
struct SweepScratch {
  std::vector<double> forward, backward;  // per i-line, or per cell (wavefront along j or k)
};
SweepScratch& scratch(std::size_t size) {
  thread_local SweepScratch s;
  if (s.forward.size() < size) {
    s.forward.resize(size);
    s.backward.resize(size);
  }
  return s;
}

// The lines' partial sums added in the lexicographic sweep's order: forward lines with k then j
// ascending, backward lines descending.
double sum_lines_in_lexicographic_order(const SweepScratch& s, int nj, int nk) {
  double change = 0.0;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j) change += s.forward[std::size_t(j + nj * k)];
  for (int k = nk - 1; k >= 0; --k)
    for (int j = nj - 1; j >= 0; --j) change += s.backward[std::size_t(j + nj * k)];
  return change;
}

// The wavefront as a pipeline: the lines (along plan.line) form a plane of rows (plan.row) by slabs
// (plan.slab); thread p owns slab range [b0_p, b1_p) and relaxes it row by row. Forward, thread p starts
// row r once thread p - 1 has finished its row r: then every line sees its lower neighbours new and its
// upper neighbours old, as in the lexicographic sweep, while at any moment the threads work on a
// diagonal of (row, thread). A thread waits only for its predecessor (never for a barrier of all), and
// sleeps while it waits, so a thread that the machine's load holds back delays only its successors.
// Backward is the mirror image (rows and slabs descending, p waits for p + 1). Progress per thread is a
// row count, one cache line each.
struct alignas(64) RowProgress {
  std::atomic<int> rows{0};
};

struct Pipeline {
  std::unique_ptr<RowProgress[]> forward, backward;
  int size = 0;
};
Pipeline& pipeline(int threads) {
  thread_local Pipeline p;
  if (p.size < threads) {
    p.forward = std::make_unique<RowProgress[]>(std::size_t(threads));
    p.backward = std::make_unique<RowProgress[]>(std::size_t(threads));
    p.size = threads;
  }
  for (int t = 0; t < threads; ++t) {
    p.forward[t].rows.store(0, std::memory_order_relaxed);
    p.backward[t].rows.store(0, std::memory_order_relaxed);
  }
  return p;
}

// A row of a thin grid's pipeline is a few microseconds of work, less than a sleeping thread takes to
// wake in a virtual machine: spin that long first (bounded, so that on a loaded machine a waiting thread
// soon gives its core back).
constexpr int row_wait_spins = 4096;

inline void wait_for_rows(const RowProgress& other, int rows) {
  int seen = other.rows.load(std::memory_order_acquire);
  for (int s = 0; seen < rows && s < row_wait_spins; ++s) {
#if defined(__x86_64__)
    __builtin_ia32_pause();
#endif
    seen = other.rows.load(std::memory_order_acquire);
  }
  while (seen < rows) {
    other.rows.wait(seen, std::memory_order_acquire);
    seen = other.rows.load(std::memory_order_acquire);
  }
}
inline void finish_row(RowProgress& mine, int rows) {
  mine.rows.store(rows, std::memory_order_release);
  mine.rows.notify_one();
}

// Lines along i keep their partial sums per line (the lexicographic grouping as it is); lines along j
// or k split the i-lines among threads, so each cell's change is kept and summed per i-line after.
double pipelined_wavefront(const SweepViews& v, const WavefrontPlan& plan) {
  const auto n = v.n();
  const int nl = n[plan.line], nr = n[plan.row], ns = n[plan.slab];
  const bool i_lines = plan.line == 0;
  const std::size_t cells = std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]);
  SweepScratch& s = scratch(i_lines ? std::size_t(n[1]) * std::size_t(n[2]) : cells);
  double* fwd = s.forward.data();
  double* bwd = s.backward.data();
  const int workers = std::min(omp_get_max_threads(), ns);
  Pipeline& pipe = pipeline(workers);
  const auto cell_at = [&](int t, int r, int b) {
    std::array<int, 3> c{};
    c[plan.line] = t;
    c[plan.row] = r;
    c[plan.slab] = b;
    return c;
  };
  const auto flat = [&](const std::array<int, 3>& c) {
    return std::size_t(c[0]) +
           std::size_t(n[0]) * (std::size_t(c[1]) + std::size_t(n[1]) * std::size_t(c[2]));
  };
  const auto relax_line = [&](int r, int b, bool forward, double* part) {
    if (i_lines) {
      const auto c = cell_at(0, r, b);
      part[c[1] + n[1] * c[2]] =
          forward ? relax_line_forward(v, nl, c[1], c[2]) : relax_line_backward(v, nl, c[1], c[2]);
      return;
    }
    for (int u = 0; u < nl; ++u) {
      const auto c = cell_at(forward ? u : nl - 1 - u, r, b);
      part[flat(c)] = v.active(c[0], c[1], c[2]) ? relax_cell(v, c[0], c[1], c[2]) : 0.0;
    }
  };
  // A thread's slabs [b0, b1) of one row. With slabs along i, the slab range of each line position is a
  // contiguous piece of an i-line, relaxed from one set of line offsets: line position outside, i
  // inside. That is another order of the same cells, which gives the same dQ: each cell still sees its
  // lower neighbours (i - 1 before it in its piece, the lower line position before its own) new and its
  // upper ones old.
  const auto relax_row = [&](int r, int b0, int b1, bool forward, double* part) {
    if (plan.slab != 0) {
      if (forward)
        for (int b = b0; b < b1; ++b) relax_line(r, b, true, part);
      else
        for (int b = b1 - 1; b >= b0; --b) relax_line(r, b, false, part);
      return;
    }
    for (int u = 0; u < nl; ++u) {
      const auto c = cell_at(forward ? u : nl - 1 - u, r, 0);
      const LineOffsets lo = line_offsets(v, c[1], c[2]);
      const int* ib = v.iblank + lo.cell;
      double* pl = part + flat(c);
      if (forward)
        for (int i = b0; i < b1; ++i) pl[i] = ib[i] == grid::iblank_active ? relax_cell(v, lo, i) : 0.0;
      else
        for (int i = b1 - 1; i >= b0; --i) pl[i] = ib[i] == grid::iblank_active ? relax_cell(v, lo, i) : 0.0;
    }
  };
#pragma omp parallel num_threads(workers)
  {
    const int p = omp_get_thread_num();
    const int team = omp_get_num_threads();  // workers, or fewer if OpenMP gives fewer
    const int b0 = int(std::int64_t(ns) * p / team);
    const int b1 = int(std::int64_t(ns) * (p + 1) / team);
    for (int r = 0; r < nr; ++r) {
      if (p > 0) wait_for_rows(pipe.forward[p - 1], r + 1);
      relax_row(r, b0, b1, true, fwd);
      finish_row(pipe.forward[p], r + 1);
    }
#pragma omp barrier
    for (int done = 0; done < nr; ++done) {
      const int r = nr - 1 - done;
      if (p < team - 1) wait_for_rows(pipe.backward[p + 1], done + 1);
      relax_row(r, b0, b1, false, bwd);
      finish_row(pipe.backward[p], done + 1);
    }
  }
  if (i_lines) return sum_lines_in_lexicographic_order(s, n[1], n[2]);
  // Per i-line sums in the order relax_line_forward / _backward add them (an inactive cell adds 0).
  double change = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j) {
      double line_sum = 0.0;
      for (int i = 0; i < n[0]; ++i) line_sum += fwd[flat({i, j, k})];
      change += line_sum;
    }
  for (int k = n[2] - 1; k >= 0; --k)
    for (int j = n[1] - 1; j >= 0; --j) {
      double line_sum = 0.0;
      for (int i = n[0] - 1; i >= 0; --i) line_sum += bwd[flat({i, j, k})];
      change += line_sum;
    }
  return change;
}

// Cost of a pipelined wavefront on `threads` threads, in units of one cell's relaxation: the last
// thread starts threads - 1 rows late, then relaxes its slabs row by row; a wait per row; strided lines
// (j, k) dearer than i-lines.
constexpr double row_wait_cost_cells = 10.0;
constexpr double strided_line_factor = 1.25;
double wavefront_cost(const std::array<int, 3>& n, const WavefrontPlan& plan, int threads) {
  const int workers = std::min(threads, n[plan.slab]);
  const double slabs_per_thread = double((n[plan.slab] + workers - 1) / workers);
  const double per_line = double(n[plan.line]) * (plan.line == 0 ? 1.0 : strided_line_factor);
  const double rows = double(n[plan.row] + workers - 1);
  return 2.0 * rows * (slabs_per_thread * per_line + row_wait_cost_cells);
}

// Red-black: one colour's cells over all i-lines in parallel, each line's change in `part`.
void relax_colour(const SweepViews& v, int colour, double* part) {
  const auto n = v.n();
  const int lines = n[1] * n[2];
#pragma omp for schedule(static)
  for (int line = 0; line < lines; ++line) {
    const int j = line % n[1];
    const int k = line / n[1];
    double s = 0.0;
    for (int i = (colour + j + k) & 1; i < n[0]; i += 2)
      if (v.active(i, j, k)) s += relax_cell(v, i, j, k);
    part[line] = s;
  }
}

double red_black_sweep(const SweepViews& v) {
  const auto n = v.n();
  const std::size_t lines = std::size_t(n[1]) * std::size_t(n[2]);
  SweepScratch& s = scratch(2 * lines);
  double* red_forward = s.forward.data();
  double* black = s.forward.data() + lines;
  double* red_backward = s.backward.data();
  // Forward red, black; backward black, red. A colour's cells read only the other colour, so the
  // backward black pass would recompute the forward one from the same values: it is left out.
#pragma omp parallel
  {
    relax_colour(v, 0, red_forward);
    relax_colour(v, 1, black);
    relax_colour(v, 0, red_backward);
  }
  double change = 0.0;
  for (double* part : {red_forward, black, red_backward})
    for (std::size_t l = 0; l < lines; ++l) change += part[l];
  return change;
}

}  // namespace

WavefrontPlan wavefront_plan(std::array<int, 3> cells, int threads) {
  WavefrontPlan best;  // lexicographic
  if (threads <= 1) return best;
  double best_cost = 2.0 * double(cells[0]) * double(cells[1]) * double(cells[2]);
  for (const WavefrontPlan& plan : {WavefrontPlan{0, 1, 2}, WavefrontPlan{0, 2, 1}, WavefrontPlan{1, 0, 2},
                                    WavefrontPlan{1, 2, 0}, WavefrontPlan{2, 0, 1}, WavefrontPlan{2, 1, 0}}) {
    if (cells[plan.slab] < 2) continue;  // one slab: no second thread
    const double c = wavefront_cost(cells, plan, threads);
    if (c < best_cost) {
      best = plan;
      best_cost = c;
    }
  }
  return best;
}

double wavefront_sweep(FlowBlock& fb, const WavefrontPlan& plan) {
  const SweepViews v(fb);
  if (plan.line < 0) return lexicographic_sweep(v);
  return pipelined_wavefront(v, plan);
}

void zero_dq(FlowBlock& fb) {
  IndexBox box = fb.dq.layout().interior();
  for (int d = 0; d < fb.flux_directions(); ++d) {
    box.lo[d] -= 1;
    box.hi[d] += 1;
  }
  const ArrayView<double> dq = fb.dq.view();
  const std::size_t len = std::size_t(box.hi[0] - box.lo[0]);
  for (int c = 0; c < 5; ++c)
    for (int k = box.lo[2]; k < box.hi[2]; ++k)
      for (int j = box.lo[1]; j < box.hi[1]; ++j) std::fill_n(&dq(box.lo[0], j, k, c), len, 0.0);
}

double symmetric_sweep(FlowBlock& fb, Smoother smoother) {
  switch (smoother) {
    case Smoother::lexicographic:
      return lexicographic_sweep(SweepViews(fb));
    case Smoother::wavefront:
      return wavefront_sweep(fb, wavefront_plan(fb.cells(), omp_get_max_threads()));
    case Smoother::red_black:
      return red_black_sweep(SweepViews(fb));
  }
  return 0.0;
}

SweepResult sgs_solve(FlowBlock& fb, int max_sweeps, double tolerance, Smoother smoother) {
  zero_dq(fb);
  SweepResult out;
  for (int s = 0; s < max_sweeps; ++s) {
    out.sweeps = s + 1;
    out.last_change = std::sqrt(symmetric_sweep(fb, smoother));
    if (s == 0) out.first_change = out.last_change;
    if (tolerance > 0.0 && s > 0 && out.last_change <= tolerance * out.first_change) break;
  }
  return out;
}

}  // namespace freeflight::flow
