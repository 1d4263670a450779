#pragma once
// The blocks of a flow run as one rank holds them (DESIGN.md "Parallelism"): what every rank knows of
// every block (its name, a description for messages, its size, its owner) and the full state of the
// blocks this rank owns. A serial run is one rank that owns every block.

#include <array>
#include <string>
#include <vector>

#include "flow/flow_block.hpp"
#include "flow/halo_plan.hpp"
#include "grid/block_interface.hpp"
#include "grid/block_split.hpp"
#include "parallel/block_distribution.hpp"

namespace freeflight::coupling {

// The blocks of the run are the pieces of the deck's blocks (grid/block_split.hpp; one piece per block
// unless [partition] max_piece_cells splits them): every list below is per piece.
struct FlowBlockSet {
  parallel::BlockDistribution distribution;
  std::vector<grid::BlockPiece> pieces;   // every piece's deck block and its cells there
  std::vector<std::string> names;         // every piece's name: its block's grid name, "/n" for piece n
  std::vector<std::string> labels;        // every piece's block's grid::describe, for messages
  std::vector<std::array<int, 3>> cells;  // every piece's cells
  std::vector<grid::BlockInterface> interfaces;  // between the pieces, receiver entries
  flow::BlockHalos halos;                        // this rank's cell ghost exchanges (flow/halo_plan.hpp)
  std::vector<flow::FlowBlock> local;            // the owned pieces: local[i] is piece distribution.local[i]

  // A cell of piece p in its deck block's 1-based numbering, for messages.
  std::array<int, 3> block_cell(std::size_t p, const std::array<int, 3>& c) const {
    return {pieces[p].cells.lo[0] + c[0] + 1, pieces[p].cells.lo[1] + c[1] + 1,
            pieces[p].cells.lo[2] + c[2] + 1};
  }
};

}  // namespace freeflight::coupling
