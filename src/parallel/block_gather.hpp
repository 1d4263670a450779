#pragma once
// Bringing per-block data to rank 0, one block at a time and in block order, for the files that hold every
// block (a Plot3D solution, a checkpoint): rank 0 never holds more than one remote block at once.

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "parallel/block_distribution.hpp"

namespace freeflight::parallel {

// Collective. For b = 0, 1, ...: the owner of block b calls produce(b); rank 0 calls consume(b, data) with
// what it produced (sent over when the owner is another rank). A throw from produce or consume does not
// stop the traffic (no rank is left waiting); once every block has passed, every rank throws the lowest
// failing rank's error (parallel/collective_error.hpp).
void gather_blocks_to_root(const BlockDistribution& d,
                           const std::function<std::vector<double>(std::size_t)>& produce,
                           const std::function<void(std::size_t, std::span<const double>)>& consume);

}  // namespace freeflight::parallel
