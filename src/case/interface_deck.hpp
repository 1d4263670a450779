#pragma once
// The many-block sections of a flow deck (docs/case-reference.md "Many blocks"): [[interface]] entries
// (a patch of one block face joined to a patch of another's, or of the same block's), [connectivity]
// (automatic joining of faces whose vertices coincide) and [partition] (blocks split into pieces when
// loaded). What can be checked without the grids is checked here: known blocks and faces, ranges on
// the faces, a proper orientation, patches of the same size.

#include <vector>

#include "case/deck_table.hpp"
#include "case/flow_block_checks.hpp"
#include "coupling/flow_run.hpp"
#include "grid/index_transform.hpp"

namespace freeflight::deck {

// Fills `c` from the root's [[interface]], [connectivity] and [partition]; `blocks` are the deck's
// blocks in order (names and cells). Returns the [[interface]] tables, one per c.interfaces entry.
std::vector<Table> parse_connectivity(const Table& root, const std::vector<BlockTables>& blocks,
                                      coupling::FlowConnectivityConfig& c);

// A CGNS-style transform [t0, t1, t2] (a's direction d runs along b's |t[d]|, reversed when negative) as
// an IndexTransform with zero offset; InputError through `t` naming `key` unless it is one of the 24
// proper orientations.
grid::IndexTransform parse_transform(const Table& t, std::string_view key);

}  // namespace freeflight::deck
