#pragma once
// The deck entries (coupling/deck_fingerprint.hpp) of a flow and of a trajectory case: what a checkpoint
// records of its deck and a restart compares.

#include <cstdint>
#include <vector>

#include "coupling/deck_fingerprint.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/trajectory_run.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::coupling {

// A hash of a grid's size and interior vertex coordinates (bit for bit).
std::uint64_t grid_hash(const grid::StructuredBlock& g);

// `grid_hashes`: one per block of cfg, in order.
std::vector<DeckEntry> flow_deck_entries(const FlowConfig& cfg,
                                         const std::vector<std::uint64_t>& grid_hashes);
std::vector<DeckEntry> trajectory_deck_entries(const TrajectoryConfig& cfg);

}  // namespace freeflight::coupling
