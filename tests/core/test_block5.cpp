#include <gtest/gtest.h>

#include <cmath>

#include "core/block5.hpp"
#include "core/ghosted_array.hpp"

using namespace freeflight;

TEST(Block5, LuSolvesAKnownSystem) {
  // A non-symmetric system needing pivots (zero in the (0,0) place), with integer solution 1..5.
  const Block5 a{{{0, 2, 1, 0, 3}, {4, 1, 0, 2, 1}, {1, 0, 5, 1, 0}, {2, 3, 1, 6, 1}, {1, 1, 2, 0, 7}}};
  const Vec5 x_exact{1, 2, 3, 4, 5};
  const Vec5 b = a * x_exact;
  EXPECT_EQ(b[0], 0 + 4 + 3 + 0 + 15);
  const Block5Lu f = lu_factor(a);
  ASSERT_FALSE(f.singular);
  const Vec5 x = lu_solve(f, b);
  // Condition number of this matrix is ~10; 1e-13 is round-off with margin.
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(x[i], x_exact[i], 1e-13);
}

TEST(Block5, LuSolveInvertsAFluxJacobianLikeBlock) {
  // Diagonally dominant, like the diagonal of an implicit operator at moderate CFL.
  Block5 a;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) a(i, j) = (i == j) ? 10.0 + i : std::sin(1.0 + i * 5 + j);
  const Block5Lu f = lu_factor(a);
  const Vec5 b{1, -2, 3, -4, 5};
  const Vec5 r = a * lu_solve(f, b) - b;
  for (double v : r) EXPECT_LT(std::abs(v), 1e-14);
}

TEST(Block5, SingularBlockIsFlagged) {
  Block5 a;  // all zeros
  EXPECT_TRUE(lu_factor(a).singular);
  EXPECT_TRUE(std::isnan(inverse(a)(0, 0)));
}

TEST(Block5, InverseNeedsPivotingAndAgreesWithLu) {
  // The pivoting system above: A A^-1 = I to round-off (condition ~10), and A^-1 b = the LU solution.
  const Block5 a{{{0, 2, 1, 0, 3}, {4, 1, 0, 2, 1}, {1, 0, 5, 1, 0}, {2, 3, 1, 6, 1}, {1, 1, 2, 0, 7}}};
  const Block5 inv = inverse(a);
  const Block5 id = a * inv;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(id(i, j), i == j ? 1.0 : 0.0, 1e-14);
  const Vec5 b{1, -2, 3, -4, 5};
  const Vec5 x = inv * b, y = lu_solve(lu_factor(a), b);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(x[i], y[i], 1e-13);
}

TEST(GhostedArray, IsContiguousInIWithGhosts) {
  GhostedArray<double> q({4, 3, 2}, 2, 5, 0.0);
  const ArrayLayout& l = q.layout();
  EXPECT_EQ(l.stride_j(), 8);
  EXPECT_EQ(l.stride_k(), 8 * 7);
  EXPECT_EQ(l.total(), 8 * 7 * 6 * 5);
  q(-2, -2, -2, 0) = 1.0;
  EXPECT_EQ(q.storage()[0], 1.0);
  q(5, 4, 3, 4) = 2.0;
  EXPECT_EQ(q.storage().back(), 2.0);
  EXPECT_EQ(&q(1, 0, 0) - &q(0, 0, 0), 1);
}
