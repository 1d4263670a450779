#pragma once
// Ghost vertices across block-to-block interfaces (issue 13): beyond a patch, a receiver's ghost vertices
// are the donor's true vertices (moved by the interface's translation), not an extrapolation, so the
// ghost cells there have the neighbour's volumes and centroids and the stencils see one smooth grid.

#include <span>

#include "grid/block_interface.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

// For every entry (blocks named by position in `blocks`): the receiver's vertices of ghost layers
// 1..block_ghosts outside its face, over the patch's vertex range (patch cells + 1 along the face), are set
// to the donor's vertex under to_donor plus the translation. Entries are applied in order; a donor vertex
// that is itself a ghost (a donor one cell thick) is taken as it is at that moment. Vertices beyond a patch's
// edges along the face (edges and corners of the block) keep their values.
void copy_interface_ghost_vertices(std::span<StructuredBlock> blocks,
                                   std::span<const BlockInterface> entries);

}  // namespace freeflight::grid
