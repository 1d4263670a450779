#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "parallel/mpi_env.hpp"

using namespace freeflight;

// These tests run on 1 rank and, through CTest, on 2 ranks (tests/parallel/main.cpp starts MPI).

TEST(Reductions, SumIsExactForIntegersAndEqualOnEveryRank) {
  const int r = parallel::rank(), p = parallel::size();
  const double s = parallel::sum(static_cast<double>(r + 1));
  EXPECT_EQ(s, p * (p + 1) / 2.0);
}

TEST(Reductions, SumAddsInRankOrderWhateverTheValues) {
  // Values whose sum depends on the order of addition in floating point: the result must be the
  // rank-order sum, bit for bit, on every rank.
  const int r = parallel::rank(), p = parallel::size();
  auto value = [](int rank) { return (rank % 2 == 0 ? 1e16 : 1.0) * (1.0 + 0.1 * rank); };
  double expected = 0.0;
  for (int i = 0; i < p; ++i) expected += value(i);
  std::vector<double> v{value(r), -value(r), 3.0};
  parallel::sum(v);
  EXPECT_EQ(v[0], expected);
  EXPECT_EQ(v[1], -expected);
  EXPECT_EQ(v[2], 3.0 * p);
  // Every rank holds the same bits.
  EXPECT_EQ(parallel::max(v[0]), parallel::min(v[0]));
}

TEST(Reductions, MaxMinAnyAndBroadcast) {
  const int r = parallel::rank(), p = parallel::size();
  EXPECT_EQ(parallel::max(static_cast<double>(r)), p - 1.0);
  EXPECT_EQ(parallel::min(static_cast<double>(r)), 0.0);
  EXPECT_EQ(parallel::any(r == p - 1), true);
  EXPECT_EQ(parallel::any(false), false);
  std::vector<double> b{r == 0 ? 42.0 : -1.0};
  parallel::broadcast(b);
  EXPECT_EQ(b[0], 42.0);
  std::vector<char> bytes;
  if (r == 0) bytes = {'o', 'k'};
  parallel::broadcast(bytes);
  ASSERT_EQ(bytes.size(), 2u);
  EXPECT_EQ(bytes[1], 'k');
}
