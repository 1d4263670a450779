#pragma once
// How the blocks of a flow case are joined (DESIGN.md "The time step in phases"; thesis §2.2): every
// block-to-block interface as receiver entries (grid/block_interface.hpp) on the deck's blocks, from
//  - the deck's [[interface]] entries, their vertices checked (and their orientation found from them
//    unless the deck gives `transform`);
//  - periodic pairs of boundary regions, which become interfaces of a block with itself shifted by the
//    period (one code path for both);
//  - the grid file's own connectivity (CGNS Zone1to1), passed in;
//  - with [connectivity] automatic, every point-matched patch of the faces nothing else covers.
// Interfaces between blocks with different prescribed motion are refused: point-matched faces that move
// apart cannot stay joined.

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "coupling/flow_run.hpp"
#include "grid/block_interface.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::coupling {

// A block's periodic regions paired in deck order: each with the first unpaired periodic region on the
// opposite face over the same cells (the pair becomes an interface of the block with itself). `unpaired`
// is the first region left without a partner (the pairs before it are found), or `none`.
struct PeriodicPairs {
  static constexpr std::size_t none = std::size_t(-1);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::size_t unpaired = none;
};
PeriodicPairs pair_periodic_regions(const std::vector<flow::BoundaryRegion>& regions);

// Throws InputError naming the interface's origin (file:line) and what does not match.
std::vector<grid::BlockInterface> connect_blocks(const FlowConfig& cfg,
                                                 std::span<const grid::StructuredBlock> grids,
                                                 std::span<const grid::BlockInterface> from_files = {});

}  // namespace freeflight::coupling
