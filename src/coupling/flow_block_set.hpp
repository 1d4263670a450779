#pragma once
// The blocks of a flow run as one rank holds them (DESIGN.md "Parallelism"): what every rank knows of
// every block (its name, a description for messages, its size, its owner) and the full state of the
// blocks this rank owns. A serial run is one rank that owns every block.

#include <array>
#include <string>
#include <vector>

#include "flow/flow_block.hpp"
#include "parallel/block_distribution.hpp"

namespace freeflight::coupling {

struct FlowBlockSet {
  parallel::BlockDistribution distribution;
  std::vector<std::string> names;         // every block's grid name
  std::vector<std::string> labels;        // every block's grid::describe, for messages
  std::vector<std::array<int, 3>> cells;  // every block's cells
  std::vector<flow::FlowBlock> local;     // the owned blocks: local[i] is block distribution.local[i]
};

}  // namespace freeflight::coupling
