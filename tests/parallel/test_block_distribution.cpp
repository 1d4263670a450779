#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "parallel/block_distribution.hpp"

using namespace freeflight;

// Pure functions of the sizes and the rank count: the same on any number of running ranks.

TEST(BlockDistribution, OneRankOwnsEverything) {
  const std::vector<std::int64_t> cells{5, 7, 3};
  const parallel::BlockDistribution d = parallel::distribute_blocks(cells, 1, 0);
  EXPECT_EQ(d.owner, (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(d.local, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(BlockDistribution, EqualBlocksGoRoundRobin) {
  const std::vector<std::int64_t> cells(5, 100);
  const parallel::BlockDistribution d = parallel::distribute_blocks(cells, 2, 1);
  EXPECT_EQ(d.owner, (std::vector<int>{0, 1, 0, 1, 0}));
  EXPECT_EQ(d.local, (std::vector<std::size_t>{1, 3}));
}

TEST(BlockDistribution, LargestFirstToTheLeastLoadedRank) {
  // 100 -> rank 0; 80 -> rank 1; 10 -> rank 1 (80 < 100); 10 -> rank 1 (90 < 100): loads 100 and 100.
  const std::vector<std::int64_t> cells{100, 10, 10, 80};
  const parallel::BlockDistribution d = parallel::distribute_blocks(cells, 2, 0);
  EXPECT_EQ(d.owner, (std::vector<int>{0, 1, 1, 1}));
  EXPECT_EQ(parallel::cells_per_rank(d, cells), (std::vector<std::int64_t>{100, 100}));
}

TEST(BlockDistribution, EveryBlockOwnedOnceAndMoreRanksThanBlocksLeavesSomeIdle) {
  const std::vector<std::int64_t> cells{4, 9, 1};
  std::vector<int> seen(cells.size(), 0);
  for (int r = 0; r < 5; ++r) {
    const parallel::BlockDistribution d = parallel::distribute_blocks(cells, 5, r);
    for (std::size_t b : d.local) {
      EXPECT_EQ(d.owner[b], r);
      ++seen[b];
    }
    if (r >= 3) {
      EXPECT_TRUE(d.local.empty());
    }
  }
  EXPECT_EQ(seen, (std::vector<int>{1, 1, 1}));
  EXPECT_THROW(parallel::distribute_blocks(cells, 2, 2), std::invalid_argument);
}
