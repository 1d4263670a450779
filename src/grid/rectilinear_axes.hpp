#pragma once
// Point location in a rectilinear block: one whose vertices are a tensor product of three increasing
// coordinate lines along x, y and z (a Cartesian interface mesh, a stretched background box). There the
// containing cell and the dual cell of centroids are three binary searches, and the trilinear maps are
// separable and linear, so cell_locator.hpp's walks and Newton inversions give the same cells and
// weights (to round-off) at a fraction of the cost: a fixed background's donor searches are most of
// the overset assembly's work in a long pinned flight.

#include <array>
#include <optional>
#include <vector>

#include "core/vec3.hpp"
#include "grid/cell_locator.hpp"
#include "grid/metrics.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

struct RectilinearAxes {
  std::array<std::vector<double>, 3> vertex;    // n_d + 1 increasing coordinates of the interior vertices
  std::array<std::vector<double>, 3> centroid;  // n_d + 2 cell centres along d, ghost layers -1 and n_d
};

// The block's axes when its vertices (interior ones exactly) and its cell centroids (the first ghost
// layer included, to 1e-9 of the local spacing) lie on increasing coordinate lines; nullopt otherwise
// (a curvilinear or turned block: cell_locator.hpp then).
std::optional<RectilinearAxes> rectilinear_axes(const StructuredBlock& block, const BlockMetrics& metrics);

// The interior cell containing p (local coordinates within inside_tolerance of the unit cube), or
// nullopt when p lies outside the block. A point on (or within the tolerance of) a face shared by two
// cells belongs to the lower one, as the donor tree's lowest index answers.
std::optional<CellHit> rectilinear_cell(const RectilinearAxes& axes, const Vec3& p);

// The dual cell of centroids around p (ghost layers -1 and n included; beyond them it extrapolates, as
// cell_locator.hpp's stencil does) and its trilinear weights.
InterpolationStencil rectilinear_stencil(const RectilinearAxes& axes, const Vec3& p);

}  // namespace freeflight::grid
