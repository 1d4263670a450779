#pragma once
// Built-in grid generators (DESIGN.md "Files users touch"). Each takes a plain parameter struct in
// consistent (SI or non-dimensional) lengths and angles in radians, returns one block with its ghost
// vertices extrapolated, and refuses bad parameters or a resulting bad cell with InputError naming the
// generator. The (i, j, k) directions are always right-handed.

#include <array>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

// Where grid points cluster along one index direction.
enum class ClusterEnd { none, low, high, both };

// A one-sided (or two-sided) hyperbolic-tangent distribution whose first (and last) cell is
// `first_spacing` times the length; end = none gives uniform spacing.
struct Clustering {
  ClusterEnd end = ClusterEnd::none;
  double first_spacing = 0.0;  // fraction of the length, 0 < first_spacing < 1/cells (or 0.5/cells for both)
};

// Points s_0 = 0 < s_1 < ... < s_cells = 1 with the given clustering. Throws InputError (naming `what`)
// when the spacing cannot be met.
std::vector<double> distribution(int cells, const Clustering& clustering, const std::string& what = "grid");

// An axis-aligned box [lo, hi] with cells (ni, nj, nk) and optional clustering per direction.
struct BoxParams {
  Vec3 lo{0.0, 0.0, 0.0};
  Vec3 hi{1.0, 1.0, 1.0};
  std::array<int, 3> cells{8, 8, 8};
  std::array<Clustering, 3> clustering{};
  std::string name = "box";
  int index = 0;
};
StructuredBlock make_box(const BoxParams& params);

// The compression ramp of thesis §3.2 (Table 3: 15 deg, 199 x 50 x 11 cells): a flat wall y = 0 from
// x = -upstream_length to the corner at x = 0, then a ramp wall y = x tan(angle) up to
// x = ramp_length (measured along x, not along the slope); a flat top at y = height; span 0 <= z <= span.
// i runs downstream (x), j from the wall to the top (y), k across the span (z). Grid lines of constant i
// are vertical; j-points are distributed between wall and top with `wall_clustering` (low end = wall),
// so a first-cell spacing is a fraction of the local column height. Any angle with |angle| < 80 deg
// whose ramp stays below the top works (negative: an expansion corner).
struct RampParams {
  double upstream_length = 0.5;
  double ramp_length = 1.5;
  double angle = 0.26179938779914943;  // 15 deg
  double height = 1.0;
  double span = 0.1;
  std::array<int, 3> cells{199, 50, 11};
  int upstream_cells = 0;  // cells ahead of the corner; 0: in proportion to the lengths
  Clustering wall_clustering{ClusterEnd::none, 0.0};
  std::string name = "ramp";
  int index = 0;
};
StructuredBlock make_ramp(const RampParams& params);

// A smoothly perturbed, stretched, non-orthogonal box for free-stream preservation tests. With
// s_d in [0, 1] the stretched index coordinate (exponential stretching of strength `stretching`;
// 0 = uniform) and L = hi - lo, vertex coordinates are
//   x_d = lo_d + L_d (s_d + shear s_{d+1} + amplitude sin(2 pi s_{d+1}) sin(2 pi s_{d+2}))   (d cyclic)
// so cells are skewed hexes with non-planar faces everywhere.
struct WavyBoxParams {
  Vec3 lo{0.0, 0.0, 0.0};
  Vec3 hi{1.0, 1.0, 1.0};
  std::array<int, 3> cells{12, 12, 12};
  double amplitude = 0.03;
  double stretching = 1.0;
  double shear = 0.2;
  std::string name = "wavy";
  int index = 0;
};
StructuredBlock make_wavy_box(const WavyBoxParams& params);

// An O-grid around a circular cylinder of axis z (DESIGN.md "Files users touch"), cut into `blocks` equal
// blocks around (1: one block whose imin and imax faces meet at a seam). Block b covers the angles
// theta from -2 pi b / blocks down to -2 pi (b + 1) / blocks (i runs clockwise seen from +z, so that
// i x j = +z), j runs radially out from the wall (jmin, r = radius) to the far field (jmax,
// r = outer_radius) with a geometric stretching from `wall_spacing` (fraction of the radial extent;
// 0: uniform; at most 1 / cells[1]), k across the span 0 <= z <= span. Block b's imax face meets block
// b+1's imin face (the last block's meets the first's) with bit-identical vertices, so
// find_interfaces joins them; the block has cells[0] / blocks cells around and is named `name` (callers
// building several blocks give each its own name and index). Cells have planar faces: the grid is the
// annulus between two inscribed polygons of cells[0] sides.
struct CylinderOGridParams {
  double radius = 0.5;
  double outer_radius = 10.0;
  double span = 0.1;
  std::array<int, 3> cells{64, 32, 1};  // of the whole O-grid: around, radial, span
  int blocks = 4;                       // blocks around; cells[0] must be a multiple
  int block = 0;                        // which block make_cylinder_block builds (0-based)
  double wall_spacing = 0.0;
  std::string name = "cylinder";
  int index = 0;
};
StructuredBlock make_cylinder_block(const CylinderOGridParams& params);

// One block around a sphere of radius `radius` at the origin out to `outer_radius`: i radially out (imin
// the wall, imax the far field), j the polar angle from 0 at jmin to pi at jmax (both faces collapse to
// the z axis: polar axes), k the azimuth from 0 at kmin to 2 pi at kmax (a seam). Right-handed. Axis and seam
// vertices coincide bit for bit; the cells next to an axis are prisms (their k-edges on the axis have zero
// length), which validate_geometry accepts. At least 2 polar and 3 azimuthal cells.
struct SphereParams {
  double radius = 0.5;
  double outer_radius = 5.0;
  std::array<int, 3> cells{8, 16, 32};  // radial, polar, azimuthal
  double wall_spacing = 0.0;            // as in CylinderOGridParams
  std::string name = "sphere";
  int index = 0;
};
StructuredBlock make_sphere(const SphereParams& params);

}  // namespace freeflight::grid
