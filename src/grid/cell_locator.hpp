#pragma once
// Point location in one block and trilinear interpolation weights over the eight surrounding cell
// centres (DESIGN.md "Overset assembly" step 4; also line probes).
//
//  1. the containing cell: a stencil walk from a hint cell (the previous point's cell, or a coarse
//     nearest-centroid guess), inverting each cell's trilinear vertex map by Newton's method and stepping
//     toward the point; a walk that leaves the block or cycles falls back to an exhaustive search over
//     cells whose bounding box holds the point, so the answer does not depend on the hint;
//  2. the interpolation stencil: the "dual cell" of 8 cell centroids (base + {0,1}^3) around the point,
//     found by the same walk on centroids, and the trilinear weights from Newton inversion of the
//     centroids' trilinear map. Linear fields are reproduced exactly (to the Newton tolerance), as
//     sum w_n x_n = p. Near a block face the stencil uses the first ghost layer (cell index -1 or n),
//     whose values the boundary conditions (or the neighbour block) provide.
//
// Weight order everywhere: n = a + 2 b + 4 c for the corner (a, b, c) in {0, 1}^3.

#include <array>
#include <optional>

#include "core/ghosted_array.hpp"
#include "core/vec3.hpp"
#include "grid/metrics.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

struct TrilinearInverse {
  Vec3 local;              // (xi, eta, zeta); inside the hex when all in [0, 1]
  bool converged = false;  // Newton converged (|step| < 1e-13) within its iteration limit
};

// Newton inversion of x(xi) = sum_n N_n(xi) corners[n] for the point p, started at `start` (by default
// the centre; a nearby guess saves iterations).
TrilinearInverse invert_trilinear(const std::array<Vec3, 8>& corners, const Vec3& p,
                                  const Vec3& start = {0.5, 0.5, 0.5});
std::array<double, 8> trilinear_weights(const Vec3& local);

struct InterpolationStencil {
  std::array<int, 3> base{0, 0, 0};  // cell (base + (a, b, c)) carries weights[a + 2b + 4c]
  std::array<double, 8> weights{};
  Vec3 local;  // position within the dual cell of centroids
};

// Local coordinates inside the unit cube up to `tol`: points on a shared face belong to either cell.
inline constexpr double inside_tolerance = 1e-10;
bool inside_unit_cube(const Vec3& local, double tol = inside_tolerance);

// A cell (any index with vertices, ghosts included) and a point's local coordinates in it.
struct CellHit {
  std::array<int, 3> cell{-1, -1, -1};
  Vec3 local;
};

// The shared building blocks of CellLocator and overset::DonorLocator (block and metrics passed in):
// the eight vertices of cell c (corner order a + 2b + 4c);
std::array<Vec3, 8> cell_corners(const StructuredBlock& block, const std::array<int, 3>& c);
// p's local coordinates in cell c when the Newton inversion converged inside it;
std::optional<Vec3> locate_in_cell(const StructuredBlock& block, const std::array<int, 3>& c, const Vec3& p);
// the stencil walk over interior cells from `start` (clamped into the block), one cell per direction
// per step toward the point; nullopt when pushed against the block boundary or after `max_steps`;
std::optional<CellHit> walk_to_cell(const StructuredBlock& block, const Vec3& p, std::array<int, 3> start,
                                    int max_steps);
// the dual cell of centroids (ghost layer -1 / n included) around p, found by the same walk on
// centroids starting from the located `cell`, and its trilinear weights.
InterpolationStencil interpolation_stencil(const BlockMetrics& metrics, const Vec3& p,
                                           const std::array<int, 3>& cell, const Vec3& local);

struct CellLocation {
  std::array<int, 3> cell{-1, -1, -1};  // interior cell (0-based) containing the point
  Vec3 local;                           // the point's coordinates in that cell's trilinear map
  InterpolationStencil stencil;
};

class CellLocator {
 public:
  // Keeps references: block and metrics must outlive the locator (and be updated together).
  CellLocator(const StructuredBlock& block, const BlockMetrics& metrics);

  // The cell containing p and its interpolation stencil, or nullopt when p is outside the block.
  // `hint` (a cell index, e.g. from the previous call) only speeds the search up.
  std::optional<CellLocation> locate(const Vec3& p, std::optional<std::array<int, 3>> hint = {}) const;

 private:
  std::optional<CellHit> exhaustive(const Vec3& p) const;
  std::array<int, 3> guess(const Vec3& p) const;

  const StructuredBlock* m_block;
  const BlockMetrics* m_metrics;
};

// sum_n w_n f(base + corner n, component).
inline double interpolate(const ArrayView<const double>& f, const InterpolationStencil& s,
                          int component = 0) {
  double v = 0.0;
  for (int n = 0; n < 8; ++n)
    v += s.weights[n] *
         f(s.base[0] + (n & 1), s.base[1] + ((n >> 1) & 1), s.base[2] + ((n >> 2) & 1), component);
  return v;
}

}  // namespace freeflight::grid
