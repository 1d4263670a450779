#pragma once
// Inside / outside of a closed triangulated surface (DESIGN.md "Overset assembly" step 2), robust to
// points on or next to the surface: a bounding-volume hierarchy over the triangles, a distance test that
// reports points within `on_tolerance` of the surface as on it, and for the others a ray-crossing parity
// decided with exact orientation predicates and a consistent tie rule, so that a ray through an edge or a
// vertex counts once. Hole cutting treats `on_surface` as inside (blanked).

#include <algorithm>
#include <memory>
#include <vector>

#include "core/vec3.hpp"
#include "overset/tri_surface.hpp"

namespace freeflight::overset {

enum class PointSide { outside, inside, on_surface };

class BoxTree;

struct Box3 {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  bool contains(const Vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
  // Grows to hold p (or b).
  void include(const Vec3& p) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  void include(const Box3& b) {  // an empty b (the default) changes nothing
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], b.lo[d]);
      hi[d] = std::max(hi[d], b.hi[d]);
    }
  }
};

class SolidBody {
 public:
  SolidBody() = default;
  // `surface` must be closed (every edge shared by exactly two triangles; std::invalid_argument naming the
  // first open edge otherwise). `on_tolerance`: relative to the surface's bounding-box diagonal.
  explicit SolidBody(TriSurface surface, double on_tolerance = 1e-10);

  PointSide classify(const Vec3& p) const;
  const Box3& bounds() const { return m_bounds; }
  const TriSurface& surface() const { return m_surface; }

 private:
  TriSurface m_surface;
  Box3 m_bounds;
  double m_tolerance = 0.0;  // absolute: on_tolerance x the bounding-box diagonal
  // The triangles' BVH; shared between copies (immutable once built) and forward-declared, since
  // box_tree.hpp includes this header for Box3.
  std::shared_ptr<const BoxTree> m_tree;
};

}  // namespace freeflight::overset
