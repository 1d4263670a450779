#pragma once
// Finite-volume metrics of one block, computed from its vertices (ghosts included):
//
//  - face_area[d]: area vectors S of the d-faces (d = 0: i-faces, 1: j-faces, 2: k-faces), pointing
//    toward increasing index d. Array sizes n = cells + e_d ({ni+1, nj, nk}, {ni, nj+1, nk},
//    {ni, nj, nk+1}), block_ghosts ghosts, 3 components. Face (i, j, k) of direction 0 lies between
//    cells (i-1, j, k) and (i, j, k) and has vertex (i, j, k) as its lower corner. S = (d1 x d2) / 2 with
//    d1, d2 the face diagonals: the exact area vector of the bilinear face through its four vertices,
//    so that the six faces of a cell close exactly (sum of outward S = 0 to round-off) and a uniform
//    free stream is preserved.
//  - the face centroid x_f, the vertex average of the face, is not stored: face_centroid() takes it from
//    the vertices (the loads' wall faces and the quality report need it, the flow solver does not, and a
//    moving block would move nine more numbers a cell at every pose).
//  - volume: cells, block_ghosts ghosts, 1 component; V = (1/3) sum_f x_f . S_f (outward), which is
//    the exact volume of the trilinear hexahedron with those bilinear faces (the vertex-average point
//    makes the trace of each face's first-moment error vanish), and satisfies the discrete divergence
//    theorem for the field x (sum_f x_f . S_f = 3 V) and for constant fields (sum_f S_f = 0) on every
//    cell. For a general linear field F = A x + c, sum_f F(x_f) . S_f = tr(A) V holds exactly on affine
//    (parallelepiped) cells; on curved cells with non-planar faces it has a second-order error
//    (~2e-4 relative on the wavy test grid), because no single point per face carries a bilinear
//    face's first-moment tensor.
//  - cell_centroid: cells, block_ghosts ghosts, 3 components; the volume-weighted centroid from the
//    pyramids (vertex average apex, one face each). Equals the vertex average for affine cells.
//
// Rigid motion: either move the vertices (apply_transform) and recompute (update_metrics), or move the
// metrics themselves (transform_metrics), which rotates S and the centroids and keeps every volume
// bit for bit (DESIGN.md "Rigid motion keeps cell volumes").

#include <array>
#include <string>

#include "core/ghosted_array.hpp"
#include "core/rigid_transform.hpp"
#include "core/vec3.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

struct BlockMetrics {
  std::array<int, 3> cells{0, 0, 0};
  std::array<GhostedArray<double>, 3> face_area;  // S per direction, 3 comps
  GhostedArray<double> volume;                    // V, 1 comp
  GhostedArray<double> cell_centroid;             // x_c, 3 comps

  Vec3 area(int dir, int i, int j, int k) const {
    const auto& s = face_area[dir];
    return {s(i, j, k, 0), s(i, j, k, 1), s(i, j, k, 2)};
  }
  Vec3 centroid(int i, int j, int k) const {
    return {cell_centroid(i, j, k, 0), cell_centroid(i, j, k, 1), cell_centroid(i, j, k, 2)};
  }
};

// The centroid x_f of face (i, j, k) of direction `dir` (face_area's indexing), the vertex average of its
// four vertices, from a block's vertex array (ghosts included): the point the volumes are measured with.
Vec3 face_centroid(const GhostedArray<double>& vertices, int dir, int i, int j, int k);

// Array layout of the d-faces of a block of `cells` (n = cells + e_d, block_ghosts ghosts, 3 comps).
ArrayLayout face_layout(std::array<int, 3> cells, int dir);

// Allocates and computes all metrics of `block` (its ghost vertices must be filled).
BlockMetrics compute_metrics(const StructuredBlock& block);

// Recomputes `metrics` in place (no allocation) after the vertices moved, e.g. each step of a rotation.
// `metrics` must come from compute_metrics on a block of the same size.
void update_metrics(const StructuredBlock& block, BlockMetrics& metrics);

// x <- T x for every vertex, ghosts included.
void apply_transform(StructuredBlock& block, const RigidTransform& transform);

// Moves the metrics rigidly: S <- R S, cell centroids <- T x; volumes unchanged.
void transform_metrics(BlockMetrics& metrics, const RigidTransform& transform);

// The metrics of the reference geometry moved rigidly to `transform`, into `metrics` (no allocation; same
// sizes, else std::invalid_argument): S = R S0, cell centroids T x0, volumes V0 bit for bit. What a rigidly
// moving block's metrics are at each pose: the same as update_metrics on the moved vertices to round-off,
// at a fraction of its cost, and with every volume and every interface face's S0 left as they were.
void place_metrics(const RigidTransform& transform, const BlockMetrics& reference, BlockMetrics& metrics);

// Refuses a block with a bad interior cell by throwing InputError naming the grid source, the block and
// the cell (1-based (i, j, k), Plot3D numbering, said in the message):
//  - left-handed: the cell volumes of the block are (nearly) all negative: the (i, j, k) directions form
//    a left-handed system; reversing one index direction fixes it;
//  - inverted: a cell of negative volume, or with a corner where its three edges form a left-handed
//    triple (a folded cell), in an otherwise right-handed block;
//  - degenerate: a cell whose volume is below 1e-12 of the cube of its longest edge (zero volume).
// Ghost cells are not checked: their geometry comes from extrapolation, not from the user.
void validate_geometry(const StructuredBlock& block, const BlockMetrics& metrics);
// The same checks from the block alone (the interior cells' volumes, computed as compute_metrics does).
void validate_geometry(const StructuredBlock& block);

// Computes metrics and validates them: the usual way to accept a user grid.
BlockMetrics checked_metrics(const StructuredBlock& block);

}  // namespace freeflight::grid
