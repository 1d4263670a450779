#pragma once
// The checks of a flow deck's blocks that need the grid itself or the whole deck, run by `check` and
// before a run makes any folder: the memory the run will need, the generator parameters (by generating
// the grid), that every periodic region has its partner, that every boundary face is covered by exactly
// one condition or interface (docs/case-reference.md "Many blocks"), that a polar axis is collapsed, and
// that a symmetry plane moves only within itself. Errors are InputErrors located at the deck key they
// concern.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "case/deck_table.hpp"
#include "coupling/flow_run.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::deck {

// Where each block of the config was written: its [[block]] table, its [[block.boundary]] tables in
// order, its [block.motion] table when given, its cells, and its grid when the parser already read it
// (Plot3D).
struct BlockTables {
  Table block;
  std::vector<Table> boundaries;
  std::optional<Table> motion;
  std::string name;
  std::optional<grid::StructuredBlock> grid;
  std::array<int, 3> cells{1, 1, 1};
};

// `interfaces[i]` is the [[interface]] table of cfg.connectivity.interfaces[i].
void check_flow_blocks(const coupling::FlowConfig& cfg, std::vector<BlockTables>& tables,
                       const std::vector<Table>& interfaces);

// "file:line" of a table (the column adds nothing when pointing at a table header), for origins.
std::string file_line(const Table& t);

}  // namespace freeflight::deck
