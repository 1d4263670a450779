// invert_lanes inverts a register of blocks without row exchanges and falls back to inverse() for any block
// whose partial pivoting would exchange rows: every result must be inverse()'s, to the bit, whether the
// block is diagonally dominant (no exchange), needs an exchange, or is singular (NaN from inverse()).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flow/inverse_lanes.hpp"

namespace freeflight::flow {
namespace {

void expect_same_bits(const Block5f& got, const Block5f& want) {
  for (int c = 0; c < 5; ++c)
    for (int r = 0; r < 5; ++r) {
      if (std::isnan(want.col[c][r])) {
        EXPECT_TRUE(std::isnan(got.col[c][r])) << r << "," << c;
        continue;
      }
      EXPECT_EQ(got.col[c][r], want.col[c][r]) << r << "," << c;
    }
}

TEST(InverseLanes, EveryBlockIsInversesWithAndWithoutRowExchanges) {
  constexpr int lanes = lane_count<Lanes>();
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int kinds[3] = {0, 0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    Block5 t[lanes];
    for (int l = 0; l < lanes; ++l) {
      const int kind = (trial + l) % 3;  // 0 dominant, 1 needs exchanges, 2 singular
      ++kinds[kind];
      for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 5; ++c) t[l].a[r][c] = u(rng) + (kind == 0 && r == c ? 6.0 : 0.0);
      if (kind == 1) t[l].a[0][0] = 1e-3;  // a small first pivot: partial pivoting exchanges rows
      if (kind == 2)
        for (int c = 0; c < 5; ++c) t[l].a[3][c] = 2.0 * t[l].a[1][c];  // rank 4
    }
    Block5f got[lanes];
    invert_lanes(t, got);
    for (int l = 0; l < lanes; ++l) expect_same_bits(got[l], from_transpose(inverse(t[l])));
  }
  EXPECT_GT(kinds[0], 0);
  EXPECT_GT(kinds[1], 0);
  EXPECT_GT(kinds[2], 0);
}

}  // namespace
}  // namespace freeflight::flow
