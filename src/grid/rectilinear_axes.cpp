#include "grid/rectilinear_axes.hpp"

#include <algorithm>
#include <cmath>

namespace freeflight::grid {

namespace {

// Relative to the local spacing: centroids computed cell by cell differ from their line by round-off.
constexpr double centroid_tolerance = 1e-9;

// The index b in [0, size - 2] of the interval line[b] <= x < line[b + 1] (clamped at the ends).
int interval(const std::vector<double>& line, double x) {
  const auto it = std::upper_bound(line.begin(), line.end(), x);
  const long b = long(it - line.begin()) - 1;
  return int(std::clamp(b, 0L, long(line.size()) - 2));
}

bool increasing(const std::vector<double>& line) {
  return std::adjacent_find(line.begin(), line.end(), [](double a, double b) { return !(b > a); }) ==
         line.end();
}

}  // namespace

std::optional<RectilinearAxes> rectilinear_axes(const StructuredBlock& block, const BlockMetrics& metrics) {
  const std::array<int, 3> n = block.cells();
  const GhostedArray<double>& x = block.vertices();
  RectilinearAxes a;
  for (int d = 0; d < 3; ++d) {
    for (int m = 0; m <= n[d]; ++m) {
      std::array<int, 3> v{0, 0, 0};
      v[std::size_t(d)] = m;
      a.vertex[std::size_t(d)].push_back(x(v[0], v[1], v[2], d));
    }
    if (!increasing(a.vertex[std::size_t(d)])) return std::nullopt;
  }
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        if (x(i, j, k, 0) != a.vertex[0][std::size_t(i)] || x(i, j, k, 1) != a.vertex[1][std::size_t(j)] ||
            x(i, j, k, 2) != a.vertex[2][std::size_t(k)])
          return std::nullopt;
  for (int d = 0; d < 3; ++d)
    for (int m = -1; m <= n[d]; ++m) {
      std::array<int, 3> c{0, 0, 0};
      c[std::size_t(d)] = m;
      a.centroid[std::size_t(d)].push_back(metrics.cell_centroid(c[0], c[1], c[2], d));
    }
  for (int d = 0; d < 3; ++d)
    if (!increasing(a.centroid[std::size_t(d)])) return std::nullopt;
  for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
      for (int i = -1; i <= n[0]; ++i) {
        const std::array<int, 3> c{i, j, k};
        for (int d = 0; d < 3; ++d) {
          const std::vector<double>& line = a.centroid[std::size_t(d)];
          const std::size_t m = std::size_t(c[std::size_t(d)] + 1);
          const double h = m + 1 < line.size() ? line[m + 1] - line[m] : line[m] - line[m - 1];
          if (!(std::abs(metrics.cell_centroid(i, j, k, d) - line[m]) <= centroid_tolerance * h))
            return std::nullopt;
        }
      }
  return a;
}

std::optional<CellHit> rectilinear_cell(const RectilinearAxes& axes, const Vec3& p) {
  CellHit hit;
  for (int d = 0; d < 3; ++d) {
    const std::vector<double>& line = axes.vertex[std::size_t(d)];
    int c = interval(line, p[d]);
    auto local_in = [&](int cell) {
      return (p[d] - line[std::size_t(cell)]) / (line[std::size_t(cell) + 1] - line[std::size_t(cell)]);
    };
    double local = local_in(c);
    if (!(local >= -inside_tolerance && local <= 1.0 + inside_tolerance)) return std::nullopt;
    // On (or within the tolerance of) a face shared with the cell below: that one, as the tree's lowest
    // index among the cells that hold the point.
    if (c > 0 && local <= inside_tolerance && local_in(c - 1) <= 1.0 + inside_tolerance)
      local = local_in(--c);
    hit.cell[std::size_t(d)] = c;
    hit.local[d] = local;
  }
  return hit;
}

InterpolationStencil rectilinear_stencil(const RectilinearAxes& axes, const Vec3& p) {
  InterpolationStencil s;
  for (int d = 0; d < 3; ++d) {
    const std::vector<double>& line = axes.centroid[std::size_t(d)];
    const int b = interval(line, p[d]);  // 0 is the ghost layer -1
    s.base[std::size_t(d)] = b - 1;
    s.local[d] = (p[d] - line[std::size_t(b)]) / (line[std::size_t(b) + 1] - line[std::size_t(b)]);
  }
  s.weights = trilinear_weights(s.local);
  return s;
}

}  // namespace freeflight::grid
