#include "grid/interface_ghosts.hpp"

namespace freeflight::grid {

void copy_interface_ghost_vertices(std::span<StructuredBlock> blocks,
                                   std::span<const BlockInterface> entries) {
  for (const BlockInterface& f : entries) {
    StructuredBlock& r = blocks[std::size_t(f.block)];
    const StructuredBlock& d = blocks[std::size_t(f.donor)];
    const int dir = side_dir(f.side);
    IndexBox v = f.cells;
    for (int e = 0; e < 3; ++e) v.hi[e] += 1;  // cells -> their vertices
    if (side_is_high(f.side)) {
      v.lo[dir] = r.cells()[dir] + 1;
      v.hi[dir] = r.cells()[dir] + 1 + block_ghosts;
    } else {
      v.lo[dir] = -block_ghosts;
      v.hi[dir] = 0;
    }
    for_each_index(v, [&](int i, int j, int k) {
      const auto g = f.to_donor.vertex({i, j, k});
      r.set_vertex(i, j, k, d.vertex(g[0], g[1], g[2]) + f.translation);
    });
  }
}

}  // namespace freeflight::grid
