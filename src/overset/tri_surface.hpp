#pragma once
// Triangulated body surfaces for hole cutting (DESIGN.md "Overset assembly" step 2; thesis §2.2.2): the
// wall faces of a superblock's grids split into triangles, their vertices welded across block-to-block
// interfaces so that the surface is one connected mesh, and open surfaces (a fin root embedded in the
// store, a half body on a symmetry plane) closed by capping their boundary loops or by an explicit
// closing surface.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "overset/overset_grid.hpp"

namespace freeflight::overset {

struct TriSurface {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>>
      triangles;  // counter-clockwise seen from outside (outward normal)
};

// The wall patches of `grids` (one superblock), in their reference coordinates, each quad face split
// into two triangles with outward normals (pointing into the flow, out of the solid), vertices within
// `weld_tolerance` times the smallest wall edge of each other merged into one point.
TriSurface wall_surface(std::span<const OversetGrid* const> grids, double weld_tolerance = 1e-6);

// The closed loops of boundary edges (edges used by one triangle only), each a list of point indices in
// the order that walks the loop with the surface on the left.
std::vector<std::vector<std::uint32_t>> boundary_loops(const TriSurface& s);

// Closes every boundary loop of `s` with a cap (triangles from the loop's centroid, oriented so that the
// closed surface keeps outward normals). Returns the number of loops capped.
int cap_boundary_loops(TriSurface& s);

// A closing surface given as a structured sheet of ni x nj points (i fastest), triangulated.
TriSurface sheet_surface(std::span<const Vec3> points, int ni, int nj);

// Appends `b` to `a` (point indices of b shifted).
void append(TriSurface& a, const TriSurface& b);

// Merges points within `tolerance` (absolute) of each other into one (the first in point order keeps its
// coordinates) and drops the triangles that lose a vertex by it: joins an appended closing surface to the
// wall surface it closes.
void weld(TriSurface& s, double tolerance);

// Flips triangles so that every edge shared by two triangles is walked in opposite directions, each
// connected piece taking the orientation of its first triangle: the wall triangles come first, so a closing
// sheet appended (and welded) after them takes theirs whichever way its points run. Returns the number of
// triangles flipped; std::invalid_argument when a piece cannot be oriented (a Moebius strip).
int orient_consistently(TriSurface& s);

// The enclosed volume (divergence theorem; exact for a closed, consistently oriented surface).
double enclosed_volume(const TriSurface& s);

}  // namespace freeflight::overset
