#pragma once
// Automatic block-to-block interfaces (issue 13): every point-matched patch between block faces, found
// from coincident vertices. Any pair of faces may match (two blocks, or a block with itself: an O-grid
// seam, a C-grid wake cut), over whole faces or parts of them, in any of the 24 proper relative
// orientations. A face may be split into several patches (a T-junction, partial overlaps); each patch is a
// maximal rectangle of face cells with one transform.
//
// Two vertices coincide when their distance is at most relative_tolerance times the smallest nonzero edge
// at each of them (so the tolerance follows the local cell size). A face cell joins a face cell of another
// face when all four corners coincide under one proper transform; faces that touch only along a line give
// nothing. Face cells of zero area (a face collapsed to a polar axis or a point) never match, and no face
// cell matches itself (the triangles next to a pole would, under a reflection).

#include <array>
#include <span>
#include <vector>

#include "core/index_box.hpp"
#include "grid/block_face.hpp"
#include "grid/block_interface.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

// Which face cells of each block may be joined: all at first; a caller excludes the regions its deck
// already covers with boundary conditions (two walls of a thin plate have coincident vertices, but must not
// be joined) or with explicit interfaces.
class FaceMasks {
 public:
  FaceMasks() = default;
  // One entry per block (its interior cells), in the order of the blocks given to find_interfaces.
  explicit FaceMasks(std::span<const std::array<int, 3>> block_cells);

  // Excludes the face cells of `cells` (flow::BoundaryRegion convention: interior cells whose face on
  // `side` is meant, the range along the side's own direction ignored; clipped to the face).
  void exclude(int block, Side side, const IndexBox& cells);
  // Whether the face on `side` of interior cell `cell` may be joined (cell[side_dir(side)] is ignored).
  bool available(int block, Side side, const std::array<int, 3>& cell) const;

 private:
  std::vector<std::array<int, 3>> m_cells;
  std::vector<std::array<std::vector<char>, 6>> m_excluded;  // per block and side, one flag per face cell
};

// The coincidence tolerance at vertex v of b: relative_tolerance times the shortest edge there that is not
// collapsed (shorter than 1e-10 of the longest: a polar axis whose points differ by round-off).
double coincidence_tolerance(const StructuredBlock& b, const std::array<int, 3>& v,
                             double relative_tolerance);

// Every patch, as receiver entries for both sides (an interface between A and B gives an entry for A and
// one for B, reversed() of each other; a seam of one block gives two entries of that block). Blocks are
// named by their position in `blocks`; `available` (nullptr: every face cell) masks faces; origin is
// "automatic", translation zero (periodic pairs do not touch: they come from the deck). Entries come sorted
// by (block, side, patch corner k, j, i). Where a face cell could join more than one other (faces stacked
// three deep), the first in (block, side, cell) order wins. Throws std::invalid_argument for a negative
// tolerance.
std::vector<BlockInterface> find_interfaces(std::span<const StructuredBlock> blocks,
                                            const FaceMasks* available, double relative_tolerance);

}  // namespace freeflight::grid
