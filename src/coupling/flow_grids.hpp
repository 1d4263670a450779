#pragma once
// The grids of a flow case's blocks: generated, or read from their Plot3D or CGNS files, each file read
// once however many of its blocks the deck uses.

#include <vector>

#include "coupling/flow_run.hpp"
#include "grid/block_interface.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::coupling {

// Multiplies every vertex coordinate of `g` (ghost vertices included) by `scale` (FlowConfig::grid_scale);
// a scale of 1 leaves the grid untouched, bit for bit.
void scale_grid(grid::StructuredBlock& g, double scale);

// Grid b is the deck's block b (index b), in flow units (scaled by cfg.grid_scale). With `from_files`, also
// the files' interfaces (file_interfaces below) from the same reads. Throws InputError naming the file.
std::vector<grid::StructuredBlock> make_grids(const FlowConfig& cfg,
                                              std::vector<grid::BlockInterface>* from_files = nullptr);

// The interfaces a CGNS file defines (Zone1to1) between zones the deck uses, as receiver entries on the
// deck's block numbers; an interface to a zone the deck leaves out is dropped (that face then needs a
// condition of its own, which the coverage check demands).
std::vector<grid::BlockInterface> file_interfaces(const FlowConfig& cfg);

}  // namespace freeflight::coupling
