#include "grid/metrics.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"

namespace freeflight::grid {

namespace {

constexpr std::array<int, 3> unit(int d) { return {d == 0 ? 1 : 0, d == 1 ? 1 : 0, d == 2 ? 1 : 0}; }

template <class T>
Vec3 get3(const ArrayView<T>& a, int i, int j, int k) {
  return {a(i, j, k, 0), a(i, j, k, 1), a(i, j, k, 2)};
}
void put3(const ArrayView<double>& a, int i, int j, int k, const Vec3& v) {
  a(i, j, k, 0) = v.x;
  a(i, j, k, 1) = v.y;
  a(i, j, k, 2) = v.z;
}

// Face (i, j, k) of direction d: vertex (i,j,k) is the lower corner; e1, e2 are the other two directions
// in cyclic order, so (v2 - v0) x (v3 - v1) / 2 points toward +d for a right-handed (i, j, k).
struct FaceGeometry {
  Vec3 area, centroid;
};
FaceGeometry face_geometry(const ArrayView<const double>& x, int d, int i, int j, int k) {
  const auto e1 = unit((d + 1) % 3);
  const auto e2 = unit((d + 2) % 3);
  const Vec3 v0 = get3(x, i, j, k);
  const Vec3 v1 = get3(x, i + e1[0], j + e1[1], k + e1[2]);
  const Vec3 v2 = get3(x, i + e1[0] + e2[0], j + e1[1] + e2[1], k + e1[2] + e2[2]);
  const Vec3 v3 = get3(x, i + e2[0], j + e2[1], k + e2[2]);
  return {0.5 * cross(v2 - v0, v3 - v1), 0.25 * ((v0 + v1) + (v2 + v3))};
}

// Cell (i, j, k) from its vertices and its six faces (`face(d, high)`): V = (1/3) sum_f (x_f - x0) .
// S_f,out with x0 the vertex average (subtracting x0 changes nothing in exact arithmetic, as sum S_f,out
// = 0, and keeps round-off relative to the cell size), and the centroid.
struct CellGeometry {
  double volume;
  Vec3 centroid;
};
template <class Face>
CellGeometry cell_geometry(const ArrayView<const double>& x, int i, int j, int k, const Face& face) {
  Vec3 x0{};
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) x0 += get3(x, i + di, j + dj, k + dk);
  x0 *= 0.125;
  double v = 0.0;
  Vec3 moment{};  // sum over pyramids of V_f * (3/4)(x_f - x0)
  for (int d = 0; d < 3; ++d) {
    const FaceGeometry lo = face(d, false), hi = face(d, true);
    const Vec3 rlo = lo.centroid - x0;
    const Vec3 rhi = hi.centroid - x0;
    const double vlo = -dot(rlo, lo.area) / 3.0;  // outward S on the low face is -S
    const double vhi = dot(rhi, hi.area) / 3.0;
    v += vlo + vhi;
    moment += (0.75 * vlo) * rlo + (0.75 * vhi) * rhi;
  }
  return {v, std::abs(v) > 1e-300 ? x0 + moment / v : x0};
}

void check_sizes(const StructuredBlock& block, const BlockMetrics& m) {
  if (m.cells != block.cells() || m.volume.layout().n != block.cells())
    throw RunError(describe(block) + ": metrics were built for a block of another size");
}

}  // namespace

Vec3 face_centroid(const GhostedArray<double>& vertices, int dir, int i, int j, int k) {
  return face_geometry(vertices.view(), dir, i, j, k).centroid;
}

ArrayLayout face_layout(std::array<int, 3> cells, int dir) {
  std::array<int, 3> n = cells;
  n[dir] += 1;
  return ArrayLayout{n, block_ghosts, 3};
}

BlockMetrics compute_metrics(const StructuredBlock& block) {
  BlockMetrics m;
  m.cells = block.cells();
  for (int d = 0; d < 3; ++d) {
    const ArrayLayout l = face_layout(m.cells, d);
    m.face_area[d] = GhostedArray<double>(l.n, block_ghosts, 3, 0.0);
  }
  m.volume = GhostedArray<double>(m.cells, block_ghosts, 1, 0.0);
  m.cell_centroid = GhostedArray<double>(m.cells, block_ghosts, 3, 0.0);
  update_metrics(block, m);
  return m;
}

void update_metrics(const StructuredBlock& block, BlockMetrics& m) {
  check_sizes(block, m);
  const ArrayView<const double> x = block.vertices().view();

  for (int d = 0; d < 3; ++d) {
    const ArrayView<double> s = m.face_area[d].view();
    for_each_index(m.face_area[d].layout().with_ghosts(),
                   [&](int i, int j, int k) { put3(s, i, j, k, face_geometry(x, d, i, j, k).area); });
  }

  // Each cell takes its faces' centroids from the vertices again (face_geometry's arithmetic: the same
  // bits as a stored array's), and their areas from the array.
  const ArrayView<double> vol = m.volume.view();
  const ArrayView<double> xc = m.cell_centroid.view();
  std::array<ArrayView<const double>, 3> s;
  for (int d = 0; d < 3; ++d) s[d] = std::as_const(m.face_area[d]).view();
  for_each_index(m.volume.layout().with_ghosts(), [&](int i, int j, int k) {
    const CellGeometry g = cell_geometry(x, i, j, k, [&](int d, bool high) {
      const auto e = unit(d);
      const int ih = i + (high ? e[0] : 0), jh = j + (high ? e[1] : 0), kh = k + (high ? e[2] : 0);
      return FaceGeometry{get3(s[d], ih, jh, kh), face_geometry(x, d, ih, jh, kh).centroid};
    });
    vol(i, j, k) = g.volume;
    put3(xc, i, j, k, g.centroid);
  });
}

void apply_transform(StructuredBlock& block, const RigidTransform& t) {
  const ArrayView<double> x = block.vertices().view();
  for_each_index(block.vertices().layout().with_ghosts(),
                 [&](int i, int j, int k) { put3(x, i, j, k, t.apply(get3(x, i, j, k))); });
}

void transform_metrics(BlockMetrics& m, const RigidTransform& t) {
  for (int d = 0; d < 3; ++d) {
    const ArrayView<double> s = m.face_area[d].view();
    for_each_index(m.face_area[d].layout().with_ghosts(),
                   [&](int i, int j, int k) { put3(s, i, j, k, t.apply_vector(get3(s, i, j, k))); });
  }
  const ArrayView<double> xc = m.cell_centroid.view();
  for_each_index(m.cell_centroid.layout().with_ghosts(),
                 [&](int i, int j, int k) { put3(xc, i, j, k, t.apply(get3(xc, i, j, k))); });
}

void place_metrics(const RigidTransform& t, const BlockMetrics& reference, BlockMetrics& m) {
  auto same_size = [](const auto& a, const auto& b) { return a.storage().size() == b.storage().size(); };
  bool fits = reference.cells == m.cells && same_size(reference.volume, m.volume) &&
              same_size(reference.cell_centroid, m.cell_centroid);
  for (int d = 0; d < 3; ++d) fits = fits && same_size(reference.face_area[d], m.face_area[d]);
  if (!fits) throw std::invalid_argument("place_metrics: the reference metrics are of another block");
  // Component-major arrays: point q's components at q, q + n, q + 2n.
  auto move = [](const GhostedArray<double>& from, GhostedArray<double>& to, auto&& map) {
    const std::int64_t n = from.layout().stride_comp();
    const double* a = from.storage().data();
    double* b = to.storage().data();
    for (std::int64_t q = 0; q < n; ++q) {
      const Vec3 v = map(Vec3{a[q], a[q + n], a[q + 2 * n]});
      b[q] = v.x;
      b[q + n] = v.y;
      b[q + 2 * n] = v.z;
    }
  };
  const auto rotate = [&](const Vec3& v) { return t.apply_vector(v); };
  const auto place = [&](const Vec3& x) { return t.apply(x); };
  for (int d = 0; d < 3; ++d) move(reference.face_area[d], m.face_area[d], rotate);
  move(reference.cell_centroid, m.cell_centroid, place);
  std::copy(reference.volume.storage().begin(), reference.volume.storage().end(), m.volume.storage().begin());
}

namespace {

// Longest of the 12 edges of cell (i, j, k).
double longest_edge(const ArrayView<const double>& x, int i, int j, int k) {
  double h2 = 0.0;
  for (int d = 0; d < 3; ++d) {
    const auto e = unit(d), e1 = unit((d + 1) % 3), e2 = unit((d + 2) % 3);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const int i0 = i + a * e1[0] + b * e2[0], j0 = j + a * e1[1] + b * e2[1],
                  k0 = k + a * e1[2] + b * e2[2];
        h2 = std::max(h2, norm2(get3(x, i0 + e[0], j0 + e[1], k0 + e[2]) - get3(x, i0, j0, k0)));
      }
  }
  return std::sqrt(h2);
}

// Smallest triple product of the three edges at a corner, over the eight corners, each edge pointing
// into the cell along +i, +j, +k as seen from that corner (positive for a right-handed, unfolded cell).
double min_corner_triple(const ArrayView<const double>& x, int i, int j, int k) {
  double t = 1e300;
  for (int c = 0; c < 2; ++c)
    for (int b = 0; b < 2; ++b)
      for (int a = 0; a < 2; ++a) {
        const Vec3 p = get3(x, i + a, j + b, k + c);
        const Vec3 ei = (get3(x, i + 1 - a, j + b, k + c) - p) * (a ? -1.0 : 1.0);
        const Vec3 ej = (get3(x, i + a, j + 1 - b, k + c) - p) * (b ? -1.0 : 1.0);
        const Vec3 ek = (get3(x, i + a, j + b, k + 1 - c) - p) * (c ? -1.0 : 1.0);
        t = std::min(t, dot(ei, cross(ej, ek)));
      }
  return t;
}

std::string cell_name(int i, int j, int k) {
  return fmt::format("cell (i, j, k) = ({}, {}, {}) (1-based, Plot3D numbering)", i + 1, j + 1, k + 1);
}

}  // namespace

namespace {

// The checks of validate_geometry on the interior cells' volumes `vol`.
void validate_volumes(const StructuredBlock& block, const ArrayView<const double>& vol) {
  const ArrayView<const double> x = block.vertices().view();
  // A relative threshold: 1e-12 h^3 is far below any usable cell (aspect ratios of 1e4 in two
  // directions give 1e-8 h^3) and far above the round-off of V (~1e-16 h^3).
  constexpr double degenerate_fraction = 1e-12;

  std::int64_t negative = 0;
  std::array<int, 3> first_negative{-1, -1, -1};
  for_each_index(block.cell_box(), [&](int i, int j, int k) {
    const double h = longest_edge(x, i, j, k);
    if (vol(i, j, k) < -degenerate_fraction * h * h * h) {
      if (negative++ == 0) first_negative = {i, j, k};
    }
  });
  if (2 * negative > block.cell_count()) {
    const auto [i, j, k] = first_negative;
    throw InputError(fmt::format(
        "{}: left-handed grid: {} of {} cells have negative volume ({} has V = {:.6g}); the index "
        "directions (i, j, k) must form a right-handed system: reverse one of them",
        describe(block), negative, block.cell_count(), cell_name(i, j, k), vol(i, j, k)));
  }

  for (int k = 0; k < block.cells()[2]; ++k)
    for (int j = 0; j < block.cells()[1]; ++j)
      for (int i = 0; i < block.cells()[0]; ++i) {
        const double h = longest_edge(x, i, j, k);
        const double h3 = h * h * h;
        const double v = vol(i, j, k);
        if (!(std::abs(v) > degenerate_fraction * h3))  // also catches NaN coordinates
          throw InputError(
              fmt::format("{}: degenerate {}: volume {:.6g} is zero for its size (longest edge {:.6g})",
                          describe(block), cell_name(i, j, k), v, h));
        if (v < 0.0)
          throw InputError(fmt::format("{}: inverted {}: negative volume {:.6g} in a right-handed block",
                                       describe(block), cell_name(i, j, k), v));
        const double t = min_corner_triple(x, i, j, k);
        if (t < -degenerate_fraction * h3)
          throw InputError(
              fmt::format("{}: inverted (folded) {}: at one corner its edges along i, j, k are left-handed "
                          "(triple product {:.6g}) although its volume {:.6g} is positive",
                          describe(block), cell_name(i, j, k), t, v));
      }
}

}  // namespace

void validate_geometry(const StructuredBlock& block, const BlockMetrics& m) {
  check_sizes(block, m);
  validate_volumes(block, m.volume.view());
}

void validate_geometry(const StructuredBlock& block) {
  // The interior cells' volumes only, each from its own six faces: the same operations as
  // compute_metrics, so the same values, without its ghost-inflated arrays (on a grid one cell thick
  // five times its cells), which a check that keeps nothing need not allocate.
  const ArrayView<const double> x = block.vertices().view();
  GhostedArray<double> volume(block.cells(), 0, 1);
  for_each_index(block.cell_box(), [&](int i, int j, int k) {
    volume(i, j, k) =
        cell_geometry(x, i, j, k, [&](int d, bool high) {
          const auto e = unit(d);
          return high ? face_geometry(x, d, i + e[0], j + e[1], k + e[2]) : face_geometry(x, d, i, j, k);
        }).volume;
  });
  validate_volumes(block, std::as_const(volume).view());
}

BlockMetrics checked_metrics(const StructuredBlock& block) {
  BlockMetrics m = compute_metrics(block);
  validate_geometry(block, m);
  return m;
}

}  // namespace freeflight::grid
