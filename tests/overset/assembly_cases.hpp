#pragma once
// Grids and checks shared by the assembly tests: overset grids built by hand from the generators.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "grid/generators.hpp"
#include "grid/interface_detection.hpp"
#include "grid/metrics.hpp"
#include "overset/assembly.hpp"

namespace freeflight::overset::testing {

inline FacePatch whole(grid::Side side, const std::array<int, 3>& n) { return {side, {{0, 0, 0}, n}}; }

inline OversetGrid overset_grid(grid::StructuredBlock block, int superblock, int body) {
  OversetGrid g;
  g.name = block.name();
  g.label = "grid '" + block.name() + "'";
  g.superblock = superblock;
  g.body = body;
  g.block0 = std::move(block);
  g.metrics0 = grid::compute_metrics(g.block0);
  return g;
}

inline OversetGrid box_grid(Vec3 lo, Vec3 hi, std::array<int, 3> cells, int superblock, int body,
                            const char* name) {
  grid::BoxParams p;
  p.lo = lo;
  p.hi = hi;
  p.cells = cells;
  p.name = name;
  return overset_grid(grid::make_box(p), superblock, body);
}

// A near-body box: every face an overlap (receiving) boundary.
inline OversetGrid inner_box(Vec3 lo, Vec3 hi, std::array<int, 3> cells, int superblock, const char* name) {
  OversetGrid g = box_grid(lo, hi, cells, superblock, superblock, name);
  for (int s = 0; s < 6; ++s) g.overlap.push_back(whole(grid::Side(s), cells));
  return g;
}

// A sphere grid (wall at imin, overlap at imax), its k seam's ghost vertices the true ones across the
// seam, and the seam's interfaces (grid index `index`).
inline OversetGrid sphere_grid(double radius, double outer, std::array<int, 3> cells, int superblock,
                               int index, std::vector<grid::BlockInterface>& interfaces) {
  grid::SphereParams p;
  p.radius = radius;
  p.outer_radius = outer;
  p.cells = cells;
  grid::StructuredBlock b = grid::make_sphere(p);
  const int nk = cells[2], ng = grid::block_ghosts;
  for (int k = 1; k <= ng; ++k)
    for (int j = -ng; j <= cells[1] + ng; ++j)
      for (int i = -ng; i <= cells[0] + ng; ++i) {
        b.set_vertex(i, j, -k, b.vertex(i, j, nk - k));
        b.set_vertex(i, j, nk + k, b.vertex(i, j, k));
      }
  const std::vector<grid::StructuredBlock> one{b};
  for (grid::BlockInterface f : grid::find_interfaces(one, nullptr, 1e-6)) {
    f.block = index;
    f.donor = index;
    interfaces.push_back(f);
  }
  OversetGrid g = overset_grid(std::move(b), superblock, superblock);
  g.walls.push_back(whole(grid::Side::imin, cells));
  g.overlap.push_back(whole(grid::Side::imax, cells));
  return g;
}

// sum_n w_n x_n in C: a linear field's interpolated value is a . (this) + b.
inline Vec3 interpolated_position(const Assembler& a, std::span<const RigidTransform> poses, const Donor& d) {
  const auto& m = a.grids()[std::size_t(d.grid)].metrics0;
  Vec3 p{};
  for (int n = 0; n < 8; ++n)
    p += d.weights[std::size_t(n)] *
         poses[std::size_t(d.grid)].apply(
             m.centroid(d.base[0] + (n & 1), d.base[1] + ((n >> 1) & 1), d.base[2] + ((n >> 2) & 1)));
  return p;
}

// No member of a donor stencil is a hole (interior members by the assembly's iblank; ghosts by the
// ghost iblank, which is the neighbour's over interfaces and active elsewhere).
inline void expect_field_members(const Assembler&, const Assembly& r, const Donor& d) {
  for (int n = 0; n < 8; ++n)
    ASSERT_NE(r.iblank[std::size_t(d.grid)](d.base[0] + (n & 1), d.base[1] + ((n >> 1) & 1),
                                            d.base[2] + ((n >> 2) & 1)),
              grid::iblank_hole);
}

// Whether an active cell lies within 2 cells of c along one index direction (one block).
inline bool next_to_active(const GhostedArray<int>& ib, const std::array<int, 3>& n,
                           const std::array<int, 3>& c) {
  for (int d = 0; d < 3; ++d)
    for (int s : {-2, -1, 1, 2}) {
      std::array<int, 3> t = c;
      t[std::size_t(d)] += s;
      if (t[std::size_t(d)] < 0 || t[std::size_t(d)] >= n[std::size_t(d)]) continue;
      if (ib(t[0], t[1], t[2]) == grid::iblank_active) return true;
    }
  return false;
}

inline int count(const GhostedArray<int>& ib, const std::array<int, 3>& n, int value) {
  int c = 0;
  for_each_index(IndexBox{{0, 0, 0}, n}, [&](int i, int j, int k) { c += ib(i, j, k) == value; });
  return c;
}

inline void print_times(const char* name, const Assembler& a) {
  const AssemblyTimes& t = a.times();
  std::printf(
      "[ times    ] %s: %ld assemblies, boxes %.2e s, hole cut %.2e s, overlap %.2e s, fringes %.2e s, "
      "donor search %.2e s (%lld searches)\n",
      name, t.assemblies, t.boxes, t.hole_cut, t.overlap, t.fringes, t.donor_search,
      static_cast<long long>(t.donor_searches));
}

}  // namespace freeflight::overset::testing
