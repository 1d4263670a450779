#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "parallel/block_distribution.hpp"
#include "parallel/block_gather.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

using namespace freeflight;

// Like test_reductions.cpp, these run on 1 rank and on 2 ranks (parallel.two_ranks).

namespace {

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

TEST(Collective, NoFailureThrowsNothing) {
  EXPECT_NO_THROW(parallel::collectively([] {}));
}

TEST(Collective, AFailureOnTheLastRankReachesEveryRankWithItsKindAndMessage) {
  const int r = parallel::rank(), p = parallel::size();
  try {
    parallel::collectively([&] {
      if (r == p - 1) throw RunError("cell (3, 4, 1) went negative");
    });
    FAIL() << "no rank threw";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()), "cell (3, 4, 1) went negative");
  }
  try {
    parallel::collectively([&] {
      if (r == p - 1) throw InputError("bad checkpoint");
    });
    FAIL() << "no rank threw";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad checkpoint");
  }
}

TEST(Collective, TheLowestFailingRankWins) {
  const int r = parallel::rank();
  try {
    parallel::collectively([&] { throw std::runtime_error("rank " + std::to_string(r)); });
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "rank 0");
  }
}

TEST(Collective, MergeDisjointKeepsEveryBitAndMinIsElementWise) {
  const int r = parallel::rank(), p = parallel::size();
  // Entry e is owned by rank e % p; values include -0.0 and a NaN, which a sum would not carry.
  const std::vector<double> want = {0.1, -0.0, std::numeric_limits<double>::quiet_NaN(), 1e300, -3.5};
  std::vector<double> v(want.size(), 0.0);
  for (std::size_t e = 0; e < v.size(); ++e)
    if (int(e) % p == r) v[e] = want[e];
  parallel::merge_disjoint(v);
  for (std::size_t e = 0; e < v.size(); ++e) EXPECT_EQ(bits(v[e]), bits(want[e])) << e;

  std::vector<double> m = {double(r), double(p - r), 7.0};
  parallel::min(m);
  EXPECT_EQ(m, (std::vector<double>{0.0, 1.0, 7.0}));
}

TEST(Collective, BroadcastFromAnyRoot) {
  const int r = parallel::rank(), p = parallel::size();
  std::vector<char> bytes;
  if (r == p - 1) bytes = {'l', 'a', 's', 't'};
  parallel::broadcast(bytes, p - 1);
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "last");
  std::vector<double> v{double(r)};
  parallel::broadcast(v, p - 1);
  EXPECT_EQ(v[0], p - 1.0);
}

TEST(Collective, BlocksReachRankZeroInBlockOrder) {
  const int r = parallel::rank(), p = parallel::size();
  const std::vector<std::int64_t> cells{3, 1, 4, 1, 5};
  const parallel::BlockDistribution d = parallel::distribute_blocks(cells, p, r);
  auto data_of = [](std::size_t b) {  // block b: b + 1 values b + 0.25, b + 1.25, ...
    std::vector<double> v(b + 1);
    std::iota(v.begin(), v.end(), double(b) + 0.25);
    return v;
  };
  std::vector<std::size_t> order;
  parallel::gather_blocks_to_root(
      d,
      [&](std::size_t b) {
        EXPECT_TRUE(d.owns(b));
        return data_of(b);
      },
      [&](std::size_t b, std::span<const double> data) {
        EXPECT_EQ(r, 0);
        order.push_back(b);
        const std::vector<double> want = data_of(b);
        EXPECT_EQ(std::vector<double>(data.begin(), data.end()), want);
      });
  if (r == 0) {
    EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  }
}

TEST(Collective, AProducerFailureStopsEveryRankWithoutHanging) {
  const int r = parallel::rank(), p = parallel::size();
  const std::vector<std::int64_t> cells{2, 2, 2, 2};
  const parallel::BlockDistribution d = parallel::distribute_blocks(cells, p, r);
  int consumed = 0;
  try {
    parallel::gather_blocks_to_root(
        d,
        [&](std::size_t b) {
          if (b == 1) throw RunError("block 2 cannot be sent");
          return std::vector<double>(3, double(b));
        },
        [&](std::size_t, std::span<const double>) { ++consumed; });
    FAIL() << "no rank threw";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()), "block 2 cannot be sent");
  }
  // Block 1 is where it failed: block 0 was written before; reaching here at all means no rank waited.
  if (r == 0) {
    EXPECT_GE(consumed, 1);
  }
}
