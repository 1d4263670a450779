// Checkpoints made to break their readers (found by the checkpoint fuzz targets, fuzz/README.md): counts
// read from a corrupt file (a flipped bit, another file) are checked against the bytes the file has left
// before anything is allocated for them, and a directory given as a checkpoint is refused: each an
// InputError naming the file, never std::bad_alloc or another exception.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "coupling/flow_checkpoint.hpp"
#include "coupling/trajectory_checkpoint.hpp"

using namespace freeflight;
using namespace freeflight::coupling;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "ff_test_checkpoint_counts";
  fs::create_directories(d);
  return d / name;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const fs::path& f, const std::string& bytes) {
  std::ofstream(f, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
}

// One block of 4 doubles per level and no residual history: the header is magic (8), steps (8), time (8),
// have_previous (4), first_l2 (5 x 8), history count (8), block count (8); then the first level's count.
constexpr std::size_t history_count_at = 8 + 8 + 8 + 4 + 40;
constexpr std::size_t block_count_at = history_count_at + 8;
constexpr std::size_t first_level_count_at = block_count_at + 8;

fs::path small_checkpoint(const std::string& name) {
  FlowCheckpoint cp;
  cp.run.state.steps_done = 3;
  cp.q = {{1.0, 2.0, 3.0, 4.0}};
  cp.q_prev = {{5.0, 6.0, 7.0, 8.0}};
  const fs::path f = scratch(name);
  write_flow_checkpoint(f, cp);
  return f;
}

void patch_count(const fs::path& f, std::size_t at, std::uint64_t value) {
  std::string b = slurp(f);
  ASSERT_GE(b.size(), at + 8);
  std::memcpy(b.data() + at, &value, 8);  // checkpoints are little-endian, as is every supported host
  spit(f, b);
}

void expect_corrupt(const fs::path& f) {
  try {
    (void)read_flow_checkpoint(f);
    ADD_FAILURE() << "a corrupt count was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("corrupt"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(FlowCheckpointCounts, TheUnpatchedFileReads) {
  const FlowCheckpoint cp = read_flow_checkpoint(small_checkpoint("good.checkpoint"));
  ASSERT_EQ(cp.q.size(), 1u);
  EXPECT_EQ(cp.q[0][3], 4.0);
  EXPECT_EQ(cp.q_prev[0][0], 5.0);
}

// 2^36 - 1 doubles (512 GiB): below the old fixed limit of 2^36, so it was allocated.
TEST(FlowCheckpointCounts, AHugeLevelSizeIsRefusedNotAllocated) {
  const fs::path f = small_checkpoint("huge_level.checkpoint");
  patch_count(f, first_level_count_at, (std::uint64_t(1) << 36) - 1);
  expect_corrupt(f);
}

TEST(FlowCheckpointCounts, AHugeLevelSizeOfASkippedBlockIsRefused) {
  const fs::path f = small_checkpoint("huge_skipped.checkpoint");
  patch_count(f, first_level_count_at, ~std::uint64_t(0));
  EXPECT_THROW((void)read_flow_checkpoint(f, [](std::size_t) { return false; }), InputError);
}

TEST(FlowCheckpointCounts, MoreBlocksOrHistoryRowsThanTheFileHoldsAreRefused) {
  const fs::path blocks = small_checkpoint("many_blocks.checkpoint");
  patch_count(blocks, block_count_at, 99999);
  expect_corrupt(blocks);
  const fs::path rows = small_checkpoint("many_rows.checkpoint");
  patch_count(rows, history_count_at, std::uint64_t(1) << 31);
  expect_corrupt(rows);
}

// A directory opens as a stream, then threw std::ios_base::failure ("internal error") on the first read.
TEST(CheckpointHostile, ADirectoryIsRefusedByBothReaders) {
  const fs::path dir = scratch("a_directory");
  fs::create_directories(dir);
  EXPECT_THROW((void)read_trajectory_checkpoint(dir), InputError);
  EXPECT_THROW((void)read_flow_checkpoint(dir), InputError);
}
