#pragma once
// Splitting large blocks into pieces along index planes (issue 13, DESIGN.md "Parallelism"): the pieces
// depend on the block sizes and a cell limit only, never on the rank count, so that any number of ranks
// runs the same pieces in the same order. The interfaces between pieces (the cut planes) and the parent
// blocks' interfaces and boundary regions are mapped onto the pieces here; the flow layer then treats a
// piece like any block.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/index_box.hpp"
#include "grid/block_face.hpp"
#include "grid/block_interface.hpp"

namespace freeflight::grid {

struct BlockPiece {
  int parent = 0;  // the block it is cut from
  IndexBox cells;  // its interior cells, in the parent's indices
};

// Recursive bisection of each block (sizes `cells`, in order) until every piece has at most max_cells
// cells: a piece is cut along its longest direction that is at least 4 cells long (ties: the lowest
// direction), at the middle plane (lo + floor(size / 2)), so no cut leaves a piece thinner than 2 cells;
// a piece with no such direction is kept however large. max_cells <= 0: one piece per block.
// Order: by parent; within a parent, depth first through the bisection, the lower half before the upper.
std::vector<BlockPiece> split_blocks(std::span<const std::array<int, 3>> cells, std::int64_t max_cells);

// Receiver entries between pieces (blocks named by their position in `pieces`):
//  - the cut planes inside each parent: the shared part of two touching pieces' faces, both ways, with a
//    pure offset as transform and origin "split";
//  - every parent interface (self-seams and periodic pairs included, translation and origin kept) on the
//    receiver pieces that touch its patch, one entry per rectangle of the patch whose first ghost layer
//    falls into one donor piece (a donor's second layer may reach into another piece: the flow layer
//    follows it through that piece's own interfaces).
// Entries are ordered by receiver piece, then side, then patch corner (k, j, i), then donor.
std::vector<BlockInterface> piece_interfaces(std::span<const BlockPiece> pieces,
                                             std::span<const std::array<int, 3>> parent_cells,
                                             std::span<const BlockInterface> parent_interfaces);

// A parent's boundary region (side, interior cells in the convention of flow::BoundaryRegion) as the
// region of `piece` in the piece's own indices (along the side's direction: the piece's boundary layer),
// or nullopt when the piece does not touch that parent face or has no cell of the region on it.
std::optional<IndexBox> clip_to_piece(Side side, const IndexBox& region_cells, const BlockPiece& piece,
                                      const std::array<int, 3>& parent_cells);

}  // namespace freeflight::grid
