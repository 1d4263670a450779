#pragma once
// Wall surfaces of generated blocks for the overset geometry tests.

#include <utility>
#include <vector>

#include "grid/generators.hpp"
#include "overset/overset_grid.hpp"
#include "overset/tri_surface.hpp"

namespace freeflight::overset::testing {

inline OversetGrid grid_of(grid::StructuredBlock block, std::vector<grid::Side> wall_sides) {
  OversetGrid g;
  g.name = block.name();
  const IndexBox cells = block.cell_box();
  g.block0 = std::move(block);
  for (grid::Side s : wall_sides) g.walls.push_back({s, cells});
  return g;
}

inline std::vector<grid::Side> all_sides() {
  using grid::Side;
  return {Side::imin, Side::imax, Side::jmin, Side::jmax, Side::kmin, Side::kmax};
}

inline TriSurface surface_of(const OversetGrid& g) {
  const OversetGrid* grids[] = {&g};
  return wall_surface(grids);
}

// The box block's walls face into the block (the flow); reversed, they bound a solid box.
inline TriSurface flipped(TriSurface s) {
  for (auto& t : s.triangles) std::swap(t[1], t[2]);
  return s;
}

// A solid box [lo, hi] triangulated on a cells[0] x cells[1] x cells[2] lattice, outward normals.
inline TriSurface solid_box(const Vec3& lo, const Vec3& hi, std::array<int, 3> cells) {
  grid::BoxParams p;
  p.lo = lo;
  p.hi = hi;
  p.cells = cells;
  return flipped(surface_of(grid_of(grid::make_box(p), all_sides())));
}

}  // namespace freeflight::overset::testing
