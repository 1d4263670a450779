#include <gtest/gtest.h>
#include <malloc.h>

#include "case/memory_estimate.hpp"
#include "core/large_pages.hpp"
#include "flow/block_pose.hpp"
#include "flow/flow_block.hpp"
#include "grid/generators.hpp"

using namespace freeflight;
using namespace freeflight::deck;

// The estimate must follow the real arrays: the memory a block of 24 x 20 x 16 cells takes (measured by
// glibc and the large-array mapper, independently of the member list the estimate walks) agrees within 5 %,
// so an array added to flow::FlowBlock and not counted (the smallest, one double per cell, is 0.6 % of the
// whole; a 5-component one 3 %) fails this once two such are missed, and any Jacobian-sized one at once. The
// estimate also counts a checkpoint's copy of two time levels, which the block itself does not hold.
TEST(MemoryEstimate, MatchesTheHeapARealBlockTakes) {
  const std::array<int, 3> n{24, 20, 16};
  // The heap and the large arrays mapped on their own (core/large_pages.hpp), which the heap does not see.
  const auto in_use = [] { return mallinfo2().uordblks + mallinfo2().hblkhd + large_pages_mapped_bytes(); };
  const std::size_t before = in_use();
  double held = 0.0;
  {
    grid::BoxParams p;
    p.cells = n;
    flow::FlowBlock fb;
    fb.grid = grid::make_box(p);
    flow::initialise_block(fb, Vec5{1.0, 0.5, 0.0, 0.0, 1.0 / 1.4}, 1.4);
    held = double(in_use() - before);
  }
  // A sanitizer's allocator is invisible to mallinfo2 (it reports nothing): nothing to compare then.
  if (held < 1e5) GTEST_SKIP() << "mallinfo2 does not see this allocator";
  const double checkpoint_copy = 2.0 * 5.0 * sizeof(double) * (n[0] + 4) * (n[1] + 4) * (n[2] + 4);
  EXPECT_NEAR(flow_block_bytes(n) - checkpoint_copy, held, 0.05 * held);
}

// A turning block keeps its reference geometry besides (flow::RigidReference): the same 5 % against what
// the first turn takes from the heap.
TEST(MemoryEstimate, CountsWhatATurningBlockKeeps) {
  const std::array<int, 3> n{24, 20, 16};
  const auto in_use = [] { return mallinfo2().uordblks + mallinfo2().hblkhd + large_pages_mapped_bytes(); };
  grid::BoxParams p;
  p.cells = n;
  flow::FlowBlock fb;
  fb.grid = grid::make_box(p);
  flow::initialise_block(fb, Vec5{1.0, 0.5, 0.0, 0.0, 1.0 / 1.4}, 1.4);
  flow::GridPose turned;
  turned.pose.R = Mat3::identity();
  turned.omega = {0.0, 0.3, 0.0};
  const std::size_t before = in_use();
  flow::set_grid_pose(fb, turned);
  const double held = double(in_use() - before);
  if (held < 1e5) GTEST_SKIP() << "mallinfo2 does not see this allocator";
  EXPECT_NEAR(flow_block_bytes(n, true) - flow_block_bytes(n), held, 0.05 * held);
}

TEST(MemoryEstimate, GrowsWithTheCellsAndNeverOverflows) {
  const double small = flow_block_bytes({10, 10, 10}), big = flow_block_bytes({100, 100, 100});
  EXPECT_GT(big / small, 300.0);  // ghost layers weigh less on the larger block
  // A million cubed (10^18 cells) is a finite, huge number of bytes, not a wrapped integer.
  const double huge = flow_block_bytes({1'000'000, 1'000'000, 1'000'000});
  EXPECT_GT(huge, 1e20);
  EXPECT_TRUE(std::isfinite(huge));
}

TEST(MemoryEstimate, PhysicalMemoryIsKnownHere) {
  const std::optional<double> m = physical_memory_bytes();
  ASSERT_TRUE(m);
  EXPECT_GT(*m, 64.0 * 1024 * 1024);
  EXPECT_EQ(human_bytes(1.5 * 1024 * 1024 * 1024), "1.5 GiB");
  EXPECT_EQ(human_bytes(820.0 * 1024 * 1024), "820 MiB");
}
