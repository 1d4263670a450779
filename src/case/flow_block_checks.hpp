#pragma once
// The checks of a flow deck's blocks that need the grid itself, run by `check` and before a run makes
// any folder: the memory the run will need, the generator parameters (by generating the grid), that
// every boundary face has exactly one condition, and that a symmetry plane moves only within itself.
// Errors are InputErrors located at the deck key they concern.

#include <optional>
#include <vector>

#include "case/deck_table.hpp"
#include "coupling/flow_run.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::deck {

// Where each block of the config was written: its [[block]] table, its [[block.boundary]] tables in
// order, its [block.motion] table when given, and its grid when the parser already read it (Plot3D).
struct BlockTables {
  Table block;
  std::vector<Table> boundaries;
  std::optional<Table> motion;
  std::string name;
  std::optional<grid::StructuredBlock> grid;
};

void check_flow_blocks(const coupling::FlowConfig& cfg, std::vector<BlockTables>& tables);

}  // namespace freeflight::deck
