#include "flow/smoother.hpp"

#include <algorithm>
#include <cmath>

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

double lexicographic_sweep(FlowBlock& fb) {
  const auto n = fb.cells();
  double change = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        if (active(fb, i, j, k)) change += relax_cell(fb, i, j, k);
  for (int k = n[2] - 1; k >= 0; --k)
    for (int j = n[1] - 1; j >= 0; --j)
      for (int i = n[0] - 1; i >= 0; --i)
        if (active(fb, i, j, k)) change += relax_cell(fb, i, j, k);
  return change;
}

}  // namespace

void zero_dq(FlowBlock& fb) {
  std::vector<double>& v = fb.dq.storage();
  std::fill(v.begin(), v.end(), 0.0);
}

double symmetric_sweep(FlowBlock& fb, Smoother smoother) {
  switch (smoother) {
    case Smoother::lexicographic:
      return lexicographic_sweep(fb);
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
