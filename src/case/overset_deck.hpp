#pragma once
// The overset settings of a flow deck (docs/case-reference.md "Overset grids"; docs/overset.md;
// coupling/overset_config.hpp): [overset] with its [[overset.closing_surface]] tables, the
// overset_priority of each [[block]], the group of each [[body]], and the `overset` boundary kind (which
// needs [overset]). A closing surface's Plot3D file is read here, so a bad one is refused before any
// folder exists. Errors are InputErrors naming file:line, the key and what was expected.

#include <vector>

#include "case/deck_table.hpp"
#include "case/flow_block_checks.hpp"
#include "coupling/flow_run.hpp"

namespace freeflight::deck {

// Fills cfg.overset. Needs cfg.blocks (with their regions, in the order of tables[k].boundaries) and
// cfg.bodies parsed already; tables[k] is where cfg.blocks[k] was written, body_table[b] the [[body]] table
// cfg.bodies[b] comes from (parse_frame_and_bodies: a free-flight component's body shares its body's group).
void parse_overset(const Table& root, const std::vector<BlockTables>& tables,
                   const std::vector<int>& body_table, coupling::FlowConfig& cfg);

}  // namespace freeflight::deck
