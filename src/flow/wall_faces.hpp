#pragma once
// The faces of a block's tangent-wall regions and the state on each (issue 8 item 3): one evaluation
// shared by the loads (flow/surface_loads.hpp), the wall-surface table and the surface VTK output
// (coupling/), so that what is integrated and what is plotted are the same numbers.
//
// The state on a wall face is the average of its interior cell and its first ghost, the value the wall
// condition imposes (flow/boundary.cpp): the density and pressure of the interior cell (the reflection
// keeps them) and the mirrored velocity's mean, whose velocity relative to the wall is tangential.

#include <array>
#include <cmath>

#include "core/block5.hpp"
#include "core/index_box.hpp"
#include "core/vec3.hpp"
#include "flow/boundary.hpp"
#include "flow/flow_block.hpp"

namespace freeflight::flow {

struct WallFace {
  std::array<int, 3> cell{};   // the interior cell next to the wall (0-based)
  std::array<int, 3> ghost{};  // its first ghost across the wall
  std::array<int, 3> face{};   // the face's index in its direction's face layout
  int dir = 0;                 // the face direction (grid::side_dir of the region's side)
  bool high = false;           // on the region's high side
  int body = -1;               // BoundaryRegion::body of its region
  Vec3 s_into_fluid{};         // area vector (|S| = area) pointing into the fluid
  Vec3 centroid{};             // vertex average of the face
  Vec5 w{};                    // primitive state on the face: (interior + ghost) / 2
  Vec3 grid_velocity{};        // x_t on the face: the mean of the two cells' grid velocities
  bool active = true;          // its cell solves (iblank active): else a hole or receiver of an overset
                               // assembly, whose face counts in no loads (DESIGN.md "Overset assembly")
};

// Whether the face counts in its body's loads: a tagged wall whose cell solves.
inline bool counts_in_loads(const WallFace& f) { return f.body >= 0 && f.active; }

// |V - x_t| / a on the face, from its state.
double relative_mach(const WallFace& f, double gamma);

// The face's four vertices in the cyclic order whose (v1 - v0) x (v3 - v0) points like the layout's S
// (towards increasing index), as flow/grid_motion.hpp's face_moment takes them.
std::array<Vec3, 4> face_vertices(const FlowBlock& fb, const WallFace& f);

// The wall face of region cell (i, j, k) (the region's boundary cell).
WallFace wall_face(const FlowBlock& fb, const BoundaryRegion& r, int i, int j, int k);

// Calls f(const WallFace&) for every face of every tangent-wall region of `fb`, in region order, i
// fastest within a region. The ghost primitives (fb.w) must be filled by the boundary conditions.
template <class F>
void for_each_wall_face(const FlowBlock& fb, F&& f) {
  const std::array<int, 3> n = fb.cells();
  for (const BoundaryRegion& r : fb.boundaries) {
    if (r.kind != BcKind::tangent_wall) continue;
    const int dir = side_dir(r.side);
    IndexBox box = r.cells;
    box.lo[dir] = side_is_high(r.side) ? n[dir] - 1 : 0;
    box.hi[dir] = box.lo[dir] + 1;
    for_each_index(box, [&](int i, int j, int k) { f(wall_face(fb, r, i, j, k)); });
  }
}

}  // namespace freeflight::flow
