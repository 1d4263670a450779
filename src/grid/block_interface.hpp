#pragma once
// A block-to-block interface (point-matched; DESIGN.md "The time step in phases"): one patch of a block
// face whose ghost cells and ghost vertices come from a neighbour block (possibly the same block: an
// O-grid seam or a periodic pair). An interface between blocks A and B is two entries, one per receiving
// side, so that every entry is what one block needs; `reversed` makes the other.
//
// The patch follows the convention of flow::BoundaryRegion: the interior cells of `block` whose face on
// `side` it covers (0-based, hi exclusive), the range along the side's own direction ignored.

#include <array>
#include <string>

#include "core/index_box.hpp"
#include "core/vec3.hpp"
#include "grid/block_face.hpp"
#include "grid/index_transform.hpp"

namespace freeflight::grid {

struct BlockInterface {
  int block = 0;              // the receiving block (an index among the blocks of the run)
  Side side = Side::imin;     // its face
  IndexBox cells;             // the receiving cells next to the patch (as flow::BoundaryRegion::cells)
  int donor = 0;              // the neighbour block (== block for a seam or a periodic pair)
  IndexTransform to_donor;    // receiver vertex indices -> donor vertex indices
  Vec3 translation{0, 0, 0};  // receiver position = donor position + translation (periodic; else zero)
  std::string origin;         // where it came from, for messages: "deck.toml:42", "automatic", a CGNS node
};

// The donor's face of an interface: the side of `donor` that the patch lies on.
Side donor_side(const BlockInterface& f);

// The receiver's first ghost layer over the patch (one cell thick outside `side`); its image under
// to_donor.cell is the donor's boundary layer under the patch.
IndexBox first_ghost_layer(const BlockInterface& f);

// The same interface seen from the donor: receiver and donor swapped, the inverse transform, the
// translation negated, the patch the donor's boundary cells under it.
BlockInterface reversed(const BlockInterface& f);

}  // namespace freeflight::grid
