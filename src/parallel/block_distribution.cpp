#include "parallel/block_distribution.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace freeflight::parallel {

BlockDistribution distribute_blocks(std::span<const std::int64_t> cells, int ranks, int rank) {
  if (ranks < 1 || rank < 0 || rank >= ranks) throw std::invalid_argument("distribute_blocks: bad rank");
  BlockDistribution d;
  d.rank = rank;
  d.ranks = ranks;
  d.owner.assign(cells.size(), 0);
  std::vector<std::size_t> order(cells.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cells[a] > cells[b]; });
  std::vector<std::int64_t> load(static_cast<std::size_t>(ranks), 0);
  for (std::size_t b : order) {
    const auto r = std::min_element(load.begin(), load.end()) - load.begin();  // first of the least loaded
    d.owner[b] = static_cast<int>(r);
    load[static_cast<std::size_t>(r)] += cells[b];
  }
  for (std::size_t b = 0; b < cells.size(); ++b)
    if (d.owner[b] == rank) d.local.push_back(b);
  return d;
}

std::vector<std::int64_t> cells_per_rank(const BlockDistribution& d, std::span<const std::int64_t> cells) {
  std::vector<std::int64_t> load(static_cast<std::size_t>(d.ranks), 0);
  for (std::size_t b = 0; b < d.owner.size(); ++b) load[static_cast<std::size_t>(d.owner[b])] += cells[b];
  return load;
}

}  // namespace freeflight::parallel
