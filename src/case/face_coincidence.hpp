#pragma once
// Which open boundary face cells of a deck's blocks lie on another block face (or elsewhere on their own
// block's), for the coverage check of `check` under automatic connection (docs/case-reference.md "Many
// blocks"). A point-matched interface passes this test cell by cell: the face centres of its two sides
// coincide. The interfaces themselves (orientation, offsets, patches) are found when the case is loaded.

#include <array>
#include <vector>

#include "case/boundary_coverage.hpp"
#include "core/vec3.hpp"
#include "grid/block_interface.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::deck {

// The four vertices of the face on `side` of cell c (0-based, a cell of the boundary layer), in order
// around the face.
std::array<Vec3, 4> face_vertices(const grid::StructuredBlock& g, flow::Side side, std::array<int, 3> c);

// For each block (grids[b], open[b]: its open faces), one-cell receiver entries with origin "automatic"
// for the open face cells whose centre coincides with another open face cell's, within `tolerance`
// times the smaller of the two cells' shortest face edges. Faces with a condition are not open, so they
// are never joined.
std::vector<std::vector<grid::BlockInterface>> coincident_open_cells(
    const std::vector<grid::StructuredBlock>& grids, const std::vector<std::array<OpenFace, 6>>& open,
    double tolerance);

}  // namespace freeflight::deck
