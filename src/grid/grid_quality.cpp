#include "grid/grid_quality.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"

namespace freeflight::grid {

namespace {

// An edge shorter than this fraction of its cell's longest edge is collapsed (a polar axis, a tip slit):
// such vertices coincide bit for bit in generated grids, and within single-precision round-off (~1e-7)
// in read ones; a real edge this short is far beyond any aspect-ratio limit a deck sets.
constexpr double collapsed_fraction = 1e-6;

// A corner angle within ~1e-5 rad of 180 degrees is straight: the face is a triangle with a vertex on an
// edge (the ends of a zero-thickness slit, a fin's trailing and leading edges where its tip closes), as
// generated bit for bit; a read grid's round-off stays far inside this.
constexpr double straight_cosine = -(1.0 - 1e-10);

// The 8 corners of a cell: corner a + 2b + 4c is vertex (i + a, j + b, k + c). Edge e = 4 d + m runs
// along direction d from the corner whose other two bits (in increasing direction order) are m.
constexpr int edge_of(int d, int a, int b, int c) {
  return d == 0 ? 0 + (b + 2 * c) : d == 1 ? 4 + (a + 2 * c) : 8 + (a + 2 * b);
}
constexpr int edge_start(int e) {
  const int d = e / 4, m = e % 4, lo = m & 1, hi = m >> 1;
  const int bit[3][2] = {{1, 2}, {0, 2}, {0, 1}};  // the other two directions of d
  return (lo << bit[d][0]) | (hi << bit[d][1]);
}

struct CellMeasures {
  double jacobian = 1.0;  // min over the measured corners (1 when none is measured)
  double skew = 0.0;
  double aspect = 1.0;
};

CellMeasures measure_cell(const StructuredBlock& g, int i, int j, int k) {
  std::array<Vec3, 8> v;
  for (int c = 0; c < 8; ++c) v[std::size_t(c)] = g.vertex(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
  std::array<Vec3, 12> e;
  std::array<double, 12> len;
  double longest = 0.0;
  for (int n = 0; n < 12; ++n) {
    const int s = edge_start(n), d = n / 4;
    e[std::size_t(n)] = v[std::size_t(s + (1 << d))] - v[std::size_t(s)];
    len[std::size_t(n)] = norm(e[std::size_t(n)]);
    longest = std::max(longest, len[std::size_t(n)]);
  }
  std::array<bool, 12> collapsed;
  double shortest = std::numeric_limits<double>::infinity();
  for (int n = 0; n < 12; ++n) {
    collapsed[std::size_t(n)] = len[std::size_t(n)] <= collapsed_fraction * longest;
    if (!collapsed[std::size_t(n)]) shortest = std::min(shortest, len[std::size_t(n)]);
  }
  // The corner angles of the faces: at corner c, between its edges along d1 and d2 (the face normal to the
  // third direction d3 on the corner's side), as the cosine between the edges leaving the corner.
  // Face 2 d + s (normal to d on side s) is degenerate, a triangle or less, when one of its edges is
  // collapsed or one of its corners is straight; a corner with a straight angle has no Jacobian either.
  std::array<std::array<double, 3>, 8> cosine{};
  std::array<bool, 8> straight_corner{};
  std::array<bool, 6> degenerate{};
  for (int c = 0; c < 8; ++c) {
    const int a = c & 1, b = (c >> 1) & 1, cc = c >> 2;
    const int bits[3] = {a, b, cc};
    const int ed[3] = {edge_of(0, a, b, cc), edge_of(1, a, b, cc), edge_of(2, a, b, cc)};
    for (int d3 = 0; d3 < 3; ++d3) {
      const int d1 = d3 == 0 ? 1 : 0, d2 = d3 == 2 ? 1 : 2;
      const std::size_t e1 = std::size_t(ed[d1]), e2 = std::size_t(ed[d2]);
      const std::size_t face = std::size_t(2 * d3 + bits[d3]);
      if (collapsed[e1] || collapsed[e2]) {
        degenerate[face] = true;
        continue;
      }
      // Edges along increasing index; the one that ends at the corner points into it.
      const double sign = (bits[d1] == bits[d2]) ? 1.0 : -1.0;
      const double cs = sign * dot(e[e1], e[e2]) / (len[e1] * len[e2]);
      cosine[std::size_t(c)][std::size_t(d3)] = cs;
      if (cs < straight_cosine) {
        degenerate[face] = true;
        straight_corner[std::size_t(c)] = true;
      }
    }
  }

  CellMeasures m;
  if (longest > 0.0 && std::isfinite(shortest)) m.aspect = longest / shortest;
  double max_cos = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int a = c & 1, b = (c >> 1) & 1, cc = c >> 2;
    const int bits[3] = {a, b, cc};
    const std::size_t ed[3] = {std::size_t(edge_of(0, a, b, cc)), std::size_t(edge_of(1, a, b, cc)),
                               std::size_t(edge_of(2, a, b, cc))};
    if (!collapsed[ed[0]] && !collapsed[ed[1]] && !collapsed[ed[2]] && !straight_corner[std::size_t(c)]) {
      // The edges toward increasing index at every corner: positive for a right-handed cell.
      const double det = dot(e[ed[0]], cross(e[ed[1]], e[ed[2]]));
      m.jacobian = std::min(m.jacobian, det / (len[ed[0]] * len[ed[1]] * len[ed[2]]));
    }
    // |theta - 90| is largest where |cos theta| is.
    for (int d3 = 0; d3 < 3; ++d3)
      if (!degenerate[std::size_t(2 * d3 + bits[d3])])
        max_cos = std::max(max_cos, std::abs(cosine[std::size_t(c)][std::size_t(d3)]));
  }
  // (theta_max - 90) / 90 or (90 - theta_min) / 90 = asin|cos theta| / (pi / 2).
  m.skew = std::asin(std::min(max_cos, 1.0)) / (0.5 * std::numbers::pi);
  return m;
}

void worse_if_less(WorstCell& w, double value, int i, int j, int k) {
  if (value < w.value) w = {value, {i, j, k}};
}
void worse_if_more(WorstCell& w, double value, int i, int j, int k) {
  if (value > w.value) w = {value, {i, j, k}};
}

// max(V_a / V_b, V_b / V_a); a cell without a positive volume has no finite ratio.
double volume_ratio(double a, double b) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  return lo > 0.0 ? hi / lo : std::numeric_limits<double>::infinity();
}

void measure_walls(const StructuredBlock& block, const BlockMetrics& metrics,
                   std::span<const WallPatch> walls, BlockQuality& q) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const WallPatch& w : walls) {
    const int d = side_dir(w.side);
    const int n = metrics.cells[std::size_t(d)];
    IndexBox box = w.cells;
    box.lo[std::size_t(d)] = side_is_high(w.side) ? n - 1 : 0;
    box.hi[std::size_t(d)] = box.lo[std::size_t(d)] + 1;
    for_each_index(box, [&](int i, int j, int k) {
      std::array<int, 3> low{i, j, k}, high{i, j, k};
      high[std::size_t(d)] += 1;  // the face index of the cell's high d-face
      const Vec3 a = face_centroid(block.vertices(), d, low[0], low[1], low[2]);
      const Vec3 b = face_centroid(block.vertices(), d, high[0], high[1], high[2]);
      const double h = norm(b - a);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
      ++q.wall_faces;
    });
  }
  if (q.wall_faces > 0) {
    q.min_wall_spacing = lo;
    q.max_wall_spacing = hi;
  }
}

[[noreturn]] void refuse(const StructuredBlock& block, const WorstCell& w, std::string_view measure,
                         double limit, std::string_view key) {
  throw InputError(fmt::format(
      "{}: cell ({}, {}, {}) has {} {:.4g}, beyond the limit {:.4g} (grid_quality.{})", describe(block),
      w.cell[0] + 1, w.cell[1] + 1, w.cell[2] + 1, measure, w.value, limit, key));
}

std::string cell_text(const WorstCell& w) {
  return fmt::format("({},{},{})", w.cell[0] + 1, w.cell[1] + 1, w.cell[2] + 1);
}

}  // namespace

BlockQuality block_quality(const StructuredBlock& block, const BlockMetrics& metrics,
                           std::span<const WallPatch> walls) {
  BlockQuality q;
  q.cells = block.cell_count();
  q.min_scaled_jacobian.value = std::numeric_limits<double>::infinity();
  q.min_volume.value = std::numeric_limits<double>::infinity();
  q.max_volume_ratio.value = 1.0;
  q.max_aspect_ratio.value = 1.0;
  const std::array<int, 3> n = block.cells();
  const GhostedArray<double>& vol = metrics.volume;
  for_each_index(block.cell_box(), [&](int i, int j, int k) {
    const CellMeasures m = measure_cell(block, i, j, k);
    worse_if_less(q.min_scaled_jacobian, m.jacobian, i, j, k);
    worse_if_more(q.max_skew, m.skew, i, j, k);
    worse_if_more(q.max_aspect_ratio, m.aspect, i, j, k);
    const double v = vol(i, j, k);
    worse_if_less(q.min_volume, v, i, j, k);
    // Each pair of face neighbours once, from its lower cell.
    if (i + 1 < n[0]) worse_if_more(q.max_volume_ratio, volume_ratio(v, vol(i + 1, j, k)), i, j, k);
    if (j + 1 < n[1]) worse_if_more(q.max_volume_ratio, volume_ratio(v, vol(i, j + 1, k)), i, j, k);
    if (k + 1 < n[2]) worse_if_more(q.max_volume_ratio, volume_ratio(v, vol(i, j, k + 1)), i, j, k);
  });
  measure_walls(block, metrics, walls, q);
  return q;
}

void check_quality(const StructuredBlock& block, const BlockQuality& q, const QualityLimits& limits) {
  if (q.min_scaled_jacobian.value < limits.min_scaled_jacobian)
    refuse(block, q.min_scaled_jacobian, "scaled Jacobian", limits.min_scaled_jacobian,
           "min_scaled_jacobian");
  if (q.max_skew.value > limits.max_skew) refuse(block, q.max_skew, "skew", limits.max_skew, "max_skew");
  if (q.max_aspect_ratio.value > limits.max_aspect_ratio)
    refuse(block, q.max_aspect_ratio, "aspect ratio", limits.max_aspect_ratio, "max_aspect_ratio");
  if (q.max_volume_ratio.value > limits.max_volume_ratio)
    refuse(block, q.max_volume_ratio, "volume ratio", limits.max_volume_ratio, "max_volume_ratio");
}

std::string quality_report_header() {
  return fmt::format("{:<24} {:>9} {:>9} {:<16} {:>8} {:>10} {:>9} {:>11} {:>11}", "block", "cells",
                     "min_jac", "at", "max_skew", "max_aspect", "max_vol", "wall_min", "wall_max");
}

std::string quality_report_line(const StructuredBlock& block, const BlockQuality& q) {
  const std::string wall_min = q.wall_faces > 0 ? fmt::format("{:.4e}", q.min_wall_spacing) : "-";
  const std::string wall_max = q.wall_faces > 0 ? fmt::format("{:.4e}", q.max_wall_spacing) : "-";
  return fmt::format("{:<24} {:>9} {:>9.4f} {:<16} {:>8.4f} {:>10.4g} {:>9.4g} {:>11} {:>11}", block.name(),
                     q.cells, q.min_scaled_jacobian.value, cell_text(q.min_scaled_jacobian), q.max_skew.value,
                     q.max_aspect_ratio.value, q.max_volume_ratio.value, wall_min, wall_max);
}

}  // namespace freeflight::grid
