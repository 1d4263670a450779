// Checkpoints made to break their readers (found by the checkpoint fuzz targets, fuzz/README.md): counts
// read from a corrupt file are checked against the bytes the file has left before anything is allocated
// for them, and a directory given as a checkpoint is refused: each an InputError naming the file, never
// std::bad_alloc or another exception. The patched files get a valid checksum again, as a buggy writer's
// file would have, so that these checks behind the checksum are what is tested.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "core/checksum.hpp"
#include "core/error.hpp"
#include "coupling/flow_checkpoint.hpp"
#include "coupling/trajectory_checkpoint.hpp"
#include "test_files.hpp"

using namespace freeflight;
using namespace freeflight::coupling;
namespace fs = std::filesystem;

namespace {

using test::slurp;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "ff_test_checkpoint_counts";
  fs::create_directories(d);
  return d / name;
}

void spit(const fs::path& f, const std::string& bytes) {
  std::ofstream(f, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
}

// One block of 4 doubles per level and no residual history: the payload ends in ... history count (0),
// block count (1), the first level's count (4), its first value (1.0); found by that pattern, since the
// deck entries before it have no fixed size.
struct Offsets {
  std::size_t history_count = 0, block_count = 0, first_level_count = 0;
};
Offsets offsets_of(const std::string& bytes) {
  std::string pattern(32, '\0');
  const std::uint64_t counts[3] = {0, 1, 4};
  const double first = 1.0;
  std::memcpy(pattern.data(), counts, 24);
  std::memcpy(pattern.data() + 24, &first, 8);
  const std::size_t at = bytes.find(pattern);
  EXPECT_NE(at, std::string::npos) << "the checkpoint layout changed: update this test";
  return {at, at + 8, at + 16};
}

fs::path small_checkpoint(const std::string& name) {
  FlowCheckpoint cp;
  cp.run.state.steps_done = 3;
  cp.q = {{1.0, 2.0, 3.0, 4.0}};
  cp.q_prev = {{5.0, 6.0, 7.0, 8.0}};
  const fs::path f = scratch(name);
  write_flow_checkpoint(f, cp);
  return f;
}

enum class Count { history, blocks, first_level };

// Sets a count and makes the checksum (the last 8 bytes, coupling/checkpoint_file.hpp) valid again.
void patch_count(const fs::path& f, Count which, std::uint64_t value) {
  std::string b = slurp(f);
  const Offsets o = offsets_of(b);
  const std::size_t at = which == Count::history  ? o.history_count
                         : which == Count::blocks ? o.block_count
                                                  : o.first_level_count;
  ASSERT_GE(b.size(), at + 16);
  std::memcpy(b.data() + at, &value, 8);  // checkpoints are little-endian, as is every supported host
  const std::uint64_t sum = fnv1a64(std::string_view(b).substr(0, b.size() - 8));
  std::memcpy(b.data() + b.size() - 8, &sum, 8);
  spit(f, b);
}

void expect_corrupt(const fs::path& f) {
  try {
    (void)read_flow_checkpoint(f);
    ADD_FAILURE() << "a corrupt count was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a sound checkpoint"), std::string::npos) << e.what();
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
  patch_count(f, Count::first_level, (std::uint64_t(1) << 36) - 1);
  expect_corrupt(f);
}

TEST(FlowCheckpointCounts, AHugeLevelSizeOfASkippedBlockIsRefused) {
  const fs::path f = small_checkpoint("huge_skipped.checkpoint");
  patch_count(f, Count::first_level, ~std::uint64_t(0));
  EXPECT_THROW((void)read_flow_checkpoint(f, [](std::size_t) { return false; }), InputError);
}

TEST(FlowCheckpointCounts, MoreBlocksOrHistoryRowsThanTheFileHoldsAreRefused) {
  const fs::path blocks = small_checkpoint("many_blocks.checkpoint");
  patch_count(blocks, Count::blocks, 99999);
  expect_corrupt(blocks);
  const fs::path rows = small_checkpoint("many_rows.checkpoint");
  patch_count(rows, Count::history, std::uint64_t(1) << 31);
  expect_corrupt(rows);
}

// Format 3's frame and body poses (coupling/flow_checkpoint.hpp): the body count, then per body R, t,
// velocity, omega, found after the frame offset's distinctive bytes.
fs::path checkpoint_with_a_body(const std::string& name) {
  FlowCheckpoint cp;
  cp.run.frame_offset = {1234.5, -6789.25, 0.125};
  cp.run.bodies = {motion::BodyKinematics{RigidTransform::identity(), {0.5, 0.0, 0.0}, {0.0, 0.0, 0.25}}};
  cp.q = {{1.0}};
  cp.q_prev = {{2.0}};
  const fs::path f = scratch(name);
  write_flow_checkpoint(f, cp);
  return f;
}

// Writes `value` at `offset` bytes after the frame offset's start and makes the checksum valid again.
template <class T>
void patch_after_frame(const fs::path& f, std::size_t offset, T value) {
  std::string b = slurp(f);
  const double frame[3] = {1234.5, -6789.25, 0.125};
  const std::size_t at = b.find(std::string(reinterpret_cast<const char*>(frame), 24));
  ASSERT_NE(at, std::string::npos) << "the checkpoint layout changed: update this test";
  ASSERT_GE(b.size(), at + offset + sizeof(T) + 8);
  std::memcpy(b.data() + at + offset, &value, sizeof(T));
  const std::uint64_t sum = fnv1a64(std::string_view(b).substr(0, b.size() - 8));
  std::memcpy(b.data() + b.size() - 8, &sum, 8);
  spit(f, b);
}

constexpr std::size_t body_count_at = 48;      // after X_C and V_C
constexpr std::size_t first_body_at = 48 + 8;  // its R(0,0)

TEST(FlowCheckpointCounts, FrameAndBodiesReadAndAHugeBodyCountIsRefused) {
  const fs::path good = checkpoint_with_a_body("body_good.checkpoint");
  patch_after_frame(good, body_count_at, std::uint64_t(1));  // unchanged: the patching itself is sound
  const FlowCheckpoint cp = read_flow_checkpoint(good);
  ASSERT_EQ(cp.run.bodies.size(), 1u);
  EXPECT_EQ(cp.run.bodies[0].omega, (Vec3{0.0, 0.0, 0.25}));
  const fs::path many = checkpoint_with_a_body("body_many.checkpoint");
  patch_after_frame(many, body_count_at, std::uint64_t(99999));
  expect_corrupt(many);
  const fs::path huge = checkpoint_with_a_body("body_huge.checkpoint");
  patch_after_frame(huge, body_count_at, ~std::uint64_t(0));
  expect_corrupt(huge);
}

// A pose that would put the grids at NaN or mirror them is refused, not handed to a restart.
TEST(FlowCheckpointCounts, ABodyPoseThatIsNotARotationOrNotFiniteIsRefused) {
  const fs::path nan = checkpoint_with_a_body("body_nan.checkpoint");
  patch_after_frame(nan, first_body_at + 9 * 8, std::nan(""));  // t.x
  expect_corrupt(nan);
  const fs::path mirror = checkpoint_with_a_body("body_mirror.checkpoint");
  patch_after_frame(mirror, first_body_at + 8 * 8, -1.0);  // R(2,2): a reflection, still orthonormal
  expect_corrupt(mirror);
  const fs::path stretched = checkpoint_with_a_body("body_stretched.checkpoint");
  patch_after_frame(stretched, first_body_at, 1.001);  // R(0,0)
  expect_corrupt(stretched);
  const fs::path frame = checkpoint_with_a_body("frame_inf.checkpoint");
  patch_after_frame(frame, 24, std::numeric_limits<double>::infinity());  // V_C.x
  expect_corrupt(frame);
}

// A directory opens as a stream, then threw std::ios_base::failure ("internal error") on the first read.
TEST(CheckpointHostile, ADirectoryIsRefusedByBothReaders) {
  const fs::path dir = scratch("a_directory");
  fs::create_directories(dir);
  EXPECT_THROW((void)read_trajectory_checkpoint(dir), InputError);
  EXPECT_THROW((void)read_flow_checkpoint(dir), InputError);
}
