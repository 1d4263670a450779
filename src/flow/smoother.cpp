#include "flow/smoother.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "grid/structured_block.hpp"

namespace freeflight::flow {

namespace {

constexpr std::array<int, 3> unit(int d) { return {d == 0 ? 1 : 0, d == 1 ? 1 : 0, d == 2 ? 1 : 0}; }

inline bool active(const FlowBlock& fb, int i, int j, int k) {
  return fb.grid.iblank()(i, j, k) == grid::iblank_active;
}

// One Gauss-Seidel update of cell (i, j, k) from the latest neighbour values; returns |change|^2.
inline double relax_cell(FlowBlock& fb, int i, int j, int k) {
  Vec5 r = get5(fb.rhs, i, j, k);
  for (int d = 0; d < 3; ++d) {
    const auto e = unit(d);
    const ArrayLayout& fl = fb.face_flux[d].layout();
    r = r + mul(fb.jac_plus[d][fl.offset(i, j, k)], get5(fb.dq, i - e[0], j - e[1], k - e[2]));
    r = r - mul(fb.jac_minus[d][fl.offset(i + e[0], j + e[1], k + e[2])],
                get5(fb.dq, i + e[0], j + e[1], k + e[2]));
  }
  const Vec5 x = mul(fb.diag[fb.q.layout().offset(i, j, k)], r);
  double ch = 0.0;
  for (int c = 0; c < 5; ++c) {
    const double dlt = x[c] - fb.dq(i, j, k, c);
    ch += dlt * dlt;
    fb.dq(i, j, k, c) = x[c];
  }
  return ch;
}

// The i-line (j, k) relaxed with i ascending (forward) or descending (backward); the sum of its
// changes in that order. Every ordering sums a sweep's change line by line through these, so the
// totals agree bit for bit where the dQ do.
inline double relax_line_forward(FlowBlock& fb, int ni, int j, int k) {
  double s = 0.0;
  for (int i = 0; i < ni; ++i)
    if (active(fb, i, j, k)) s += relax_cell(fb, i, j, k);
  return s;
}
inline double relax_line_backward(FlowBlock& fb, int ni, int j, int k) {
  double s = 0.0;
  for (int i = ni - 1; i >= 0; --i)
    if (active(fb, i, j, k)) s += relax_cell(fb, i, j, k);
  return s;
}

double lexicographic_sweep(FlowBlock& fb) {
  const auto n = fb.cells();
  double change = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j) change += relax_line_forward(fb, n[0], j, k);
  for (int k = n[2] - 1; k >= 0; --k)
    for (int j = n[1] - 1; j >= 0; --j) change += relax_line_backward(fb, n[0], j, k);
  return change;
}

// Partial sums of one sweep, kept between calls so that a sweep allocates only when a block is larger
// than any this thread swept before. Sweeps are called from outside parallel regions.
struct SweepScratch {
  std::vector<double> forward, backward;  // per i-line, or per cell (wavefront_cells)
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

// On diagonal d = a + b of an na x nb plane of lines, b runs from first_b(d, na) to last_b(d, nb).
inline int first_b(int d, int na) { return std::max(0, d - (na - 1)); }
inline int last_b(int d, int nb) { return std::min(d, nb - 1); }

// Wavefront of i-lines over the diagonals j + k = d. Lines of one diagonal are not neighbours in the
// 7-point stencil, so they run in parallel; diagonal d forward needs d - 1 done and d + 1 untouched,
// which is what the loop's barriers give.
double wavefront_i_lines(FlowBlock& fb) {
  const auto n = fb.cells();
  const int ni = n[0], nj = n[1], nk = n[2];
  SweepScratch& s = scratch(std::size_t(nj) * std::size_t(nk));
  double* fwd = s.forward.data();
  double* bwd = s.backward.data();
  const int diagonals = nj + nk - 1;
#pragma omp parallel
  {
    for (int d = 0; d < diagonals; ++d) {
#pragma omp for schedule(static)
      for (int k = first_b(d, nj); k <= last_b(d, nk); ++k)
        fwd[(d - k) + nj * k] = relax_line_forward(fb, ni, d - k, k);
    }
    for (int d = diagonals - 1; d >= 0; --d) {
#pragma omp for schedule(static)
      for (int k = first_b(d, nj); k <= last_b(d, nk); ++k)
        bwd[(d - k) + nj * k] = relax_line_backward(fb, ni, d - k, k);
    }
  }
  return sum_lines_in_lexicographic_order(s, nj, nk);
}

// Wavefront of lines along axis `line` (any; used for j or k) over the diagonals of the other two axes, for
// grids too thin in j or k for i-lines. Cells of one i-line are then relaxed by different threads, so
// each cell's change is kept and summed per i-line afterwards, as the lexicographic sweep sums them.
double wavefront_cells(FlowBlock& fb, int line) {
  const auto n = fb.cells();
  const int a = line == 0 ? 1 : 0;
  const int b = line == 2 ? 1 : 2;
  const int nl = n[line], na = n[a], nb = n[b];
  const std::size_t cells = std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]);
  SweepScratch& s = scratch(cells);
  double* fwd = s.forward.data();
  double* bwd = s.backward.data();
  const auto at = [&](int t, int pa, int pb) {
    std::array<int, 3> c{};
    c[line] = t;
    c[a] = pa;
    c[b] = pb;
    return c;
  };
  const auto flat = [&](const std::array<int, 3>& c) {
    return std::size_t(c[0]) +
           std::size_t(n[0]) * (std::size_t(c[1]) + std::size_t(n[1]) * std::size_t(c[2]));
  };
  const int diagonals = na + nb - 1;
#pragma omp parallel
  {
    for (int d = 0; d < diagonals; ++d) {
#pragma omp for schedule(static)
      for (int pb = first_b(d, na); pb <= last_b(d, nb); ++pb)
        for (int t = 0; t < nl; ++t) {
          const auto c = at(t, d - pb, pb);
          fwd[flat(c)] = active(fb, c[0], c[1], c[2]) ? relax_cell(fb, c[0], c[1], c[2]) : 0.0;
        }
    }
    for (int d = diagonals - 1; d >= 0; --d) {
#pragma omp for schedule(static)
      for (int pb = first_b(d, na); pb <= last_b(d, nb); ++pb)
        for (int t = nl - 1; t >= 0; --t) {
          const auto c = at(t, d - pb, pb);
          bwd[flat(c)] = active(fb, c[0], c[1], c[2]) ? relax_cell(fb, c[0], c[1], c[2]) : 0.0;
        }
    }
  }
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

// Cost of a wavefront with lines along `line` on `threads` threads, in units of one cell's relaxation:
// the slowest thread's share of every diagonal plus a barrier per diagonal, strided lines (j, k) dearer.
// The barrier's cost is of the order measured on the development machine (bench_flow's sweep).
constexpr double barrier_cost_cells = 30.0;
constexpr double strided_line_factor = 1.25;
double wavefront_cost(const std::array<int, 3>& n, int line, int threads) {
  const int a = line == 0 ? 1 : 0;
  const int b = line == 2 ? 1 : 2;
  const int diagonals = n[a] + n[b] - 1;
  double slowest = 0.0;
  for (int d = 0; d < diagonals; ++d) {
    const int lines = last_b(d, n[b]) - first_b(d, n[a]) + 1;
    slowest += double((lines + threads - 1) / threads);
  }
  const double per_line = double(n[line]) * (line == 0 ? 1.0 : strided_line_factor);
  return 2.0 * (slowest * per_line + double(diagonals) * barrier_cost_cells);
}

// Red-black: one colour's cells over all i-lines in parallel, each line's change in `part`.
void relax_colour(FlowBlock& fb, int colour, double* part) {
  const auto n = fb.cells();
  const int lines = n[1] * n[2];
#pragma omp for schedule(static)
  for (int line = 0; line < lines; ++line) {
    const int j = line % n[1];
    const int k = line / n[1];
    double s = 0.0;
    for (int i = (colour + j + k) & 1; i < n[0]; i += 2)
      if (active(fb, i, j, k)) s += relax_cell(fb, i, j, k);
    part[line] = s;
  }
}

double red_black_sweep(FlowBlock& fb) {
  const auto n = fb.cells();
  const std::size_t lines = std::size_t(n[1]) * std::size_t(n[2]);
  SweepScratch& s = scratch(2 * lines);
  double* red_forward = s.forward.data();
  double* black = s.forward.data() + lines;
  double* red_backward = s.backward.data();
  // Forward red, black; backward black, red. A colour's cells read only the other colour, so the
  // backward black pass would recompute the forward one from the same values: it is left out.
#pragma omp parallel
  {
    relax_colour(fb, 0, red_forward);
    relax_colour(fb, 1, black);
    relax_colour(fb, 0, red_backward);
  }
  double change = 0.0;
  for (double* part : {red_forward, black, red_backward})
    for (std::size_t l = 0; l < lines; ++l) change += part[l];
  return change;
}

}  // namespace

int wavefront_line_axis(std::array<int, 3> cells, int threads) {
  if (threads <= 1) return -1;
  const double lexicographic = 2.0 * double(cells[0]) * double(cells[1]) * double(cells[2]);
  int best = -1;
  double best_cost = lexicographic;
  for (int line = 0; line < 3; ++line) {
    const double c = wavefront_cost(cells, line, threads);
    if (c < best_cost) {
      best = line;
      best_cost = c;
    }
  }
  return best;
}

double wavefront_sweep(FlowBlock& fb, int line_axis) {
  if (line_axis < 0) return lexicographic_sweep(fb);
  return line_axis == 0 ? wavefront_i_lines(fb) : wavefront_cells(fb, line_axis);
}

void zero_dq(FlowBlock& fb) {
  std::vector<double>& v = fb.dq.storage();
  std::fill(v.begin(), v.end(), 0.0);
}

double symmetric_sweep(FlowBlock& fb, Smoother smoother) {
  switch (smoother) {
    case Smoother::lexicographic:
      return lexicographic_sweep(fb);
    case Smoother::wavefront:
      return wavefront_sweep(fb, wavefront_line_axis(fb.cells(), omp_get_max_threads()));
    case Smoother::red_black:
      return red_black_sweep(fb);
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
