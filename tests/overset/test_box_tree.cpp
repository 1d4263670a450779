#include "overset/box_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace freeflight::overset {
namespace {

std::vector<Box3> random_boxes(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), size(0.0, 0.2);
  std::vector<Box3> boxes(static_cast<std::size_t>(n));
  for (auto& b : boxes) {
    b.lo = {pos(rng), pos(rng), pos(rng)};
    b.hi = b.lo + Vec3{size(rng), size(rng), size(rng)};
  }
  return boxes;
}

std::vector<int> tree_containing(const BoxTree& tree, const Vec3& p) {
  std::vector<int> ids;
  tree.for_each_containing(p, [&](int id) {
    ids.push_back(id);
    return false;
  });
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<int> tree_overlapping(const BoxTree& tree, const Box3& b) {
  std::vector<int> ids;
  tree.for_each_overlapping(b, [&](int id) {
    ids.push_back(id);
    return false;
  });
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<int> brute_containing(const std::vector<Box3>& boxes, const Vec3& p) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (boxes[i].contains(p)) ids.push_back(int(i));
  return ids;
}

std::vector<int> brute_overlapping(const std::vector<Box3>& boxes, const Box3& b) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (overlaps(boxes[i], b)) ids.push_back(int(i));
  return ids;
}

void expect_same_as_brute_force(const BoxTree& tree, const std::vector<Box3>& boxes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-1.2, 1.2), size(0.0, 0.3);
  int hits = 0;
  for (int q = 0; q < 500; ++q) {
    const Vec3 p{pos(rng), pos(rng), pos(rng)};
    const auto expected = brute_containing(boxes, p);
    hits += int(expected.size());
    EXPECT_EQ(tree_containing(tree, p), expected);
    Box3 b{p, p + Vec3{size(rng), size(rng), size(rng)}};
    EXPECT_EQ(tree_overlapping(tree, b), brute_overlapping(boxes, b));
  }
  EXPECT_GT(hits, 10);  // the queries must actually hit boxes for the comparison to mean anything
}

TEST(BoxTree, QueriesMatchBruteForce) {
  for (int leaf : {1, 4, 16}) {
    const auto boxes = random_boxes(2000, 7);
    const BoxTree tree(boxes, leaf);
    expect_same_as_brute_force(tree, boxes, 11);
    // The root box is the union of all boxes.
    Box3 all;
    for (const auto& b : boxes)
      for (int d = 0; d < 3; ++d) {
        all.lo[d] = std::min(all.lo[d], b.lo[d]);
        all.hi[d] = std::max(all.hi[d], b.hi[d]);
      }
    EXPECT_EQ(tree.bounds().lo, all.lo);
    EXPECT_EQ(tree.bounds().hi, all.hi);
  }
}

TEST(BoxTree, CornerAndFacePointsAreContained) {
  const auto boxes = random_boxes(300, 3);
  const BoxTree tree(boxes);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto ids = tree_containing(tree, boxes[i].hi);  // boundary included
    EXPECT_TRUE(std::binary_search(ids.begin(), ids.end(), int(i)));
  }
}

TEST(BoxTree, RefitFollowsMovedBoxes) {
  auto boxes = random_boxes(1000, 5);
  BoxTree tree(boxes);
  // Move every box by its own random shift, so the tree topology is no longer a good split but must stay
  // correct.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> shift(-0.5, 0.5);
  for (auto& b : boxes) {
    const Vec3 s{shift(rng), shift(rng), shift(rng)};
    b.lo += s;
    b.hi += s;
  }
  tree.refit(boxes);
  expect_same_as_brute_force(tree, boxes, 13);
  EXPECT_THROW(tree.refit(std::span<const Box3>(boxes).first(10)), std::invalid_argument);
}

TEST(BoxTree, DegenerateInputs) {
  const BoxTree empty(std::span<const Box3>{});
  EXPECT_TRUE(empty.empty());
  EXPECT_TRUE(tree_containing(empty, {0, 0, 0}).empty());
  // Many identical boxes: median splits by index keep the tree shallow and every box is found.
  std::vector<Box3> same(5000, Box3{{0, 0, 0}, {1, 1, 1}});
  const BoxTree tree(same, 2);
  EXPECT_EQ(tree_containing(tree, {0.5, 0.5, 0.5}).size(), same.size());
  int count = 0;
  tree.for_each_containing({0.5, 0.5, 0.5}, [&](int) { return ++count == 3; });  // stops early
  EXPECT_EQ(count, 3);
}

}  // namespace
}  // namespace freeflight::overset
