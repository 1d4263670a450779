#pragma once
// One grid as the overset assembly sees it (DESIGN.md "Overset assembly"; thesis §2.2.1): a piece of a
// deck block with its reference geometry (identity pose, true ghost vertices across block-to-block
// interfaces), its place in the hierarchy and the face patches the assembly needs. Plain data, built once
// by coupling/ (every rank holds every grid, so that every rank can search every donor); the pose of
// each grid in frame C arrives with every assemble() call.
//
// Hierarchy: grids -> superblocks (grids joined by block-to-block faces; never cut each other) ->
// dynamic groups (`body`: superblocks that move as one rigid body; -1: the background, fixed in C) ->
// super dynamic groups (`group`: a store and its hinged parts; for loads and the 6-DOF, not for cutting).

#include <array>
#include <string>
#include <vector>

#include "core/index_box.hpp"
#include "grid/block_face.hpp"
#include "grid/metrics.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::overset {

// A patch of one face: the interior cells (0-based, hi exclusive) whose face on `side` it covers (as
// flow::BoundaryRegion::cells; the range along the side's own direction is ignored).
struct FacePatch {
  grid::Side side = grid::Side::imin;
  IndexBox cells;
};

struct OversetGrid {
  std::string name;    // the piece's name ("store", "store/2"), for messages and output
  std::string label;   // its deck block's grid::describe, for messages
  int superblock = 0;  // 0-based; the grids of one superblock never cut or receive from each other
  int body = -1;       // dynamic group (coupling's body index); -1: the background
  int group = -1;      // super dynamic group (a store and its hinged parts); -1: none
  int priority = 0;    // a higher priority wins the overlap over a finer cell (0: by cell volume alone)

  // Reference geometry at the identity pose, ghosts included (ghost vertices over interfaces are the
  // neighbour's true vertices): the donor trees are built on it once; query points are mapped into it.
  grid::StructuredBlock block0;
  grid::BlockMetrics metrics0;  // cell centroids and volumes of block0 (ghost cells included)

  std::vector<FacePatch> walls;  // tangent-wall regions: this grid's part of its superblock's body surface
  std::vector<FacePatch>
      overlap;  // regions of kind `overset`: outer boundaries that receive (fringe sources)
  std::vector<FacePatch>
      physical;  // every other physical condition (far field, symmetry, ...): its ghost
                 // cells are valid donor members where their interior image is a field cell
  std::array<int, 3> cells() const { return block0.cells(); }
};

}  // namespace freeflight::overset
