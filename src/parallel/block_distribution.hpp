#pragma once
// Which rank owns which block (DESIGN.md "Parallelism"): the one place that decides it, so that stepping,
// reductions, output, checkpoints and (later) halo exchange all agree. A rank advances only the blocks it
// owns; the assignment depends only on the block sizes and the rank count, never on timing.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace freeflight::parallel {

struct BlockDistribution {
  std::vector<int> owner;          // rank of each block
  std::vector<std::size_t> local;  // the blocks this rank owns, in increasing order
  int rank = 0;                    // this rank
  int ranks = 1;

  std::size_t blocks() const { return owner.size(); }
  bool owns(std::size_t block) const { return owner[block] == rank; }
};

// Balanced by cell count (longest processing time first): blocks in decreasing size, ties by lower index,
// each to the rank with the fewest cells so far, ties by lower rank. Equal blocks go round-robin (block b
// to rank b % ranks); more ranks than blocks leaves some ranks without any.
BlockDistribution distribute_blocks(std::span<const std::int64_t> cells, int ranks, int rank);

// The cells each rank owns.
std::vector<std::int64_t> cells_per_rank(const BlockDistribution& d, std::span<const std::int64_t> cells);

}  // namespace freeflight::parallel
