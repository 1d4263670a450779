#pragma once
// Donor search in one grid (DESIGN.md "Overset assembly" step 4): a bounding-volume hierarchy over the
// reference cell boxes, built once (grids move rigidly: a query point is mapped into the grid's
// reference frame, so the tree never needs rebuilding or refitting), a stencil walk from a hint cell
// (the previous step's donor), and the trilinear interpolation weights over the eight surrounding cell
// centres by Newton inversion (grid/cell_locator.hpp conventions: weights[a + 2b + 4c] for cell
// base + (a, b, c); the first ghost layer's centres at block boundaries). A rectilinear grid (Cartesian
// or stretched box: grid/rectilinear_axes.hpp) is searched along its coordinate lines instead, with no
// tree.

#include <array>
#include <optional>
#include <vector>

#include "core/vec3.hpp"
#include "grid/cell_locator.hpp"
#include "grid/rectilinear_axes.hpp"
#include "overset/box_tree.hpp"
#include "overset/overset_grid.hpp"
#include "overset/solid_body.hpp"

namespace freeflight::overset {

class DonorLocator {
 public:
  // Keeps a reference: `grid` must outlive the locator.
  explicit DonorLocator(const OversetGrid& grid);

  // The cell of the grid containing `p_ref` (reference coordinates) and its interpolation stencil, or
  // nullopt when the point is outside every interior cell. `hint` only speeds the search (a walk from it;
  // the tree when the walk fails), never changes the answer's cell beyond ties on shared faces.
  std::optional<grid::CellLocation> locate(const Vec3& p_ref,
                                           std::optional<std::array<int, 3>> hint = {}) const;

  // locate in two parts, for callers that need the stencil only for some cells (overlap minimisation
  // compares the containing cell's volume first): the containing cell, then its stencil.
  std::optional<grid::CellHit> containing_cell(const Vec3& p_ref,
                                               std::optional<std::array<int, 3>> hint = {}) const;
  grid::InterpolationStencil stencil(const Vec3& p_ref, const grid::CellHit& hit) const;

  // Reference bounding box of the interior cells (inflated as the tree's boxes: a point outside it is
  // outside the grid).
  const Box3& bounds() const { return m_bounds; }

  // Searched along its coordinate lines (a rectilinear grid): a search costs a few binary searches.
  bool rectilinear() const { return m_axes.has_value(); }

 private:
  std::optional<grid::CellHit> search_tree(const Vec3& p_ref) const;

  const OversetGrid* m_grid;
  std::optional<grid::RectilinearAxes> m_axes;
  Box3 m_bounds;
  BoxTree m_tree;  // (none for a rectilinear grid) over the interior cells' vertex boxes (inflated); ids: i +
                   // ni (j + nj k)
};

}  // namespace freeflight::overset
