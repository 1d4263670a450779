#pragma once
// Blocks made from another block's cells: the same block with its index directions permuted or reversed
// (tests of interface detection and deck-built multi-block grids use it to produce every orientation), and
// a box of cells cut out of a block (the pieces of grid/block_split.hpp).

#include <array>
#include <string>

#include "core/index_box.hpp"
#include "grid/index_transform.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

// `t` with the offset that maps the vertices 0..cells of a block onto 0..cells' of the reoriented block
// (cells'[t.axis[d]] = cells[d]): the map of reoriented(b, t) from b's indices to its own.
IndexTransform anchored(const IndexTransform& t, const std::array<int, 3>& cells);

// The same cells with vertex a of `b` at vertex anchored(t, b.cells()).vertex(a) of the result (t's own
// offset is ignored), iblank carried along (ghosts too), ghost vertices extrapolated anew from the
// interior (as a generator would have). Name, index and source are b's. Throws std::invalid_argument if t
// is not proper (a mirror would make the block left-handed).
StructuredBlock reoriented(const StructuredBlock& b, const IndexTransform& t);

// The interior cells `cells` (0-based, hi exclusive, inside parent.cell_box()) of `parent` as a block of
// their own: interior vertices copied; ghost vertices and ghost iblank copied from the parent's interior or
// ghost layers, which always reach two layers beyond any box of interior cells, so a piece has exactly
// the geometry the parent has there. Throws std::invalid_argument for an empty box or one not inside.
StructuredBlock extract_cells(const StructuredBlock& parent, const IndexBox& cells, std::string name,
                              int index);

}  // namespace freeflight::grid
