#include "grid/block_interface.hpp"

#include <algorithm>

namespace freeflight::grid {

Side donor_side(const BlockInterface& f) {
  const int d = side_dir(f.side);
  // Moving out of the receiver (along +d on a high side) moves into the donor: towards increasing donor
  // index exactly when the patch lies on the donor's low side.
  const int out = side_is_high(f.side) ? 1 : -1;
  return side_of(f.to_donor.axis[d], out * f.to_donor.sign[d] < 0);
}

IndexBox first_ghost_layer(const BlockInterface& f) {
  // The patch's range along its own direction is ignored, but on a high side hi is n_d and on a low side
  // lo is 0 in both conventions (a whole-block box or the boundary layer).
  const int d = side_dir(f.side);
  IndexBox g = f.cells;
  g.lo[d] = side_is_high(f.side) ? f.cells.hi[d] : -1;
  g.hi[d] = g.lo[d] + 1;
  return g;
}

BlockInterface reversed(const BlockInterface& f) {
  BlockInterface r;
  r.block = f.donor;
  r.donor = f.block;
  r.to_donor = f.to_donor.inverse();
  r.translation = -1.0 * f.translation;
  r.origin = f.origin;
  r.side = donor_side(f);
  // The receiver's first ghost layer is the donor's boundary layer under the patch.
  const IndexBox g = first_ghost_layer(f);
  const std::array<int, 3> a = f.to_donor.cell(g.lo);
  const std::array<int, 3> b = f.to_donor.cell({g.hi[0] - 1, g.hi[1] - 1, g.hi[2] - 1});
  for (int e = 0; e < 3; ++e) {
    r.cells.lo[e] = std::min(a[e], b[e]);
    r.cells.hi[e] = std::max(a[e], b[e]) + 1;
  }
  return r;
}

}  // namespace freeflight::grid
