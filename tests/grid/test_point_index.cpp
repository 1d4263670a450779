#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grid/point_index.hpp"

using namespace freeflight;
using namespace freeflight::grid;

TEST(PointIndex, RadiusQueriesAgreeWithBruteForce) {
  // A plane of points (every x equal: the tree must still split it), duplicates, and a scattered cloud.
  std::vector<Vec3> pts;
  for (int j = 0; j < 20; ++j)
    for (int k = 0; k < 15; ++k) pts.push_back({1.0, 0.1 * j, 0.07 * k});
  for (int n = 0; n < 30; ++n) pts.push_back({1.0, 0.5, 0.35});
  for (int n = 0; n < 400; ++n)
    pts.push_back({std::sin(1.3 * n), std::cos(0.7 * n * n), std::sin(0.11 * n * n)});
  const PointIndex index(pts);
  ASSERT_EQ(index.size(), pts.size());
  std::vector<std::size_t> hits;
  for (std::size_t q = 0; q < pts.size(); q += 7)
    for (double r : {0.0, 1e-9, 0.05, 0.3}) {
      hits.clear();
      index.within(pts[q], r, hits);
      std::sort(hits.begin(), hits.end());
      std::vector<std::size_t> brute;
      for (std::size_t p = 0; p < pts.size(); ++p)
        if (norm2(pts[p] - pts[q]) <= r * r) brute.push_back(p);
      EXPECT_EQ(hits, brute) << "point " << q << " radius " << r;
    }
  const PointIndex empty(std::vector<Vec3>{});
  hits.clear();
  empty.within({0, 0, 0}, 1.0, hits);
  EXPECT_TRUE(hits.empty());
}
