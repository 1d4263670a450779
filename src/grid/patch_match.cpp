#include "grid/patch_match.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace freeflight::grid {

namespace {

// The patch's face vertices: tangential ranges lo..hi (inclusive), the face plane along the side's own
// direction.
IndexBox face_vertices(const FacePatch& p, const std::array<int, 3>& cells) {
  const int d = side_dir(p.side);
  IndexBox v;
  for (int e = 0; e < 3; ++e) {
    v.lo[e] = p.cells.lo[e];
    v.hi[e] = p.cells.hi[e] + 1;
  }
  v.lo[d] = side_is_high(p.side) ? cells[d] : 0;
  v.hi[d] = v.lo[d] + 1;
  return v;
}

double smallest_edge(const StructuredBlock& b, const std::array<int, 3>& v) {
  const std::array<int, 3> nv = b.vertex_counts();
  double h = std::numeric_limits<double>::infinity();
  const Vec3 x = b.vertex(v[0], v[1], v[2]);
  for (int e = 0; e < 3; ++e)
    for (int s : {-1, 1}) {
      std::array<int, 3> w = v;
      w[e] += s;
      if (w[e] < 0 || w[e] >= nv[e]) continue;
      const double l = norm(b.vertex(w[0], w[1], w[2]) - x);
      if (l > 0.0) h = std::min(h, l);  // a collapsed edge (polar axis) has no length to compare with
    }
  return h;
}

}  // namespace

std::optional<IndexTransform> patch_transform(const FacePatch& a, const std::array<int, 3>& a_cells,
                                              const FacePatch& b, const std::array<int, 3>& b_cells,
                                              const std::array<int, 3>& axis,
                                              const std::array<int, 3>& sign) {
  IndexTransform t;
  t.axis = axis;
  t.sign = sign;
  if (!t.proper()) return std::nullopt;
  const int da = side_dir(a.side), db = side_dir(b.side);
  if (axis[da] != db) return std::nullopt;
  // Out of a (+ on a high side) must be into b (+ on b's low side).
  const int out = side_is_high(a.side) ? 1 : -1;
  const bool b_high = out * sign[da] < 0;
  if (b_high != side_is_high(b.side)) return std::nullopt;
  const IndexBox va = face_vertices(a, a_cells), vb = face_vertices(b, b_cells);
  for (int d = 0; d < 3; ++d)
    if (d != da && va.size(d) != vb.size(axis[d])) return std::nullopt;
  // a's lowest face vertex goes to b's lowest along every same-sense direction, highest when reversed.
  for (int d = 0; d < 3; ++d) {
    const int e = axis[d];
    const int target = sign[d] > 0 ? vb.lo[e] : vb.hi[e] - 1;
    t.offset[e] = target - sign[d] * va.lo[d];
  }
  return t;
}

double patch_mismatch(const StructuredBlock& a, const FacePatch& pa, const StructuredBlock& b,
                      const IndexTransform& t, const Vec3& translation) {
  const IndexBox va = face_vertices(pa, a.cells());
  const std::array<int, 3> nb = b.vertex_counts();
  double worst = 0.0;
  for_each_index(va, [&](int i, int j, int k) {
    const std::array<int, 3> w = t.vertex({i, j, k});
    for (int e = 0; e < 3; ++e)
      if (w[e] < 0 || w[e] >= nb[e]) {
        worst = std::numeric_limits<double>::infinity();
        return;
      }
    const double d = norm(a.vertex(i, j, k) - (b.vertex(w[0], w[1], w[2]) + translation));
    const double h = smallest_edge(a, {i, j, k});
    worst =
        std::max(worst, std::isfinite(h) ? d / h : (d > 0.0 ? std::numeric_limits<double>::infinity() : 0.0));
  });
  return worst;
}

std::vector<IndexTransform> matching_transforms(const StructuredBlock& a, const FacePatch& pa,
                                                const StructuredBlock& b, const FacePatch& pb,
                                                const Vec3& translation, double tolerance) {
  std::vector<IndexTransform> out;
  for (const IndexTransform& o : proper_orientations()) {
    const std::optional<IndexTransform> t = patch_transform(pa, a.cells(), pb, b.cells(), o.axis, o.sign);
    if (t && patch_mismatch(a, pa, b, *t, translation) <= tolerance) out.push_back(*t);
  }
  return out;
}

}  // namespace freeflight::grid
