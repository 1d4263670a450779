// Plot3D files made to break the reader (found by the plot3d fuzz target, fuzz/README.md): each is
// refused with an InputError naming the file, never allocated, wrapped or left to undefined behaviour.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "grid/plot3d.hpp"

using namespace freeflight;
using namespace freeflight::grid;
namespace fs = std::filesystem;

namespace {

fs::path write_text(const std::string& name, const std::string& text) {
  const fs::path d = fs::temp_directory_path() / ("ff_test_plot3d_hostile_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / name, std::ios::binary) << text;
  return d / name;
}

std::string read_error(const fs::path& f) {
  try {
    (void)read_plot3d(f);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

// One 2x2x2 block: x, y, z, then `iblank` (eight values) when not empty.
std::string one_cell(const std::string& iblank) {
  return "1\n2 2 2\n0 1 0 1 0 1 0 1\n0 0 1 1 0 0 1 1\n0 0 0 0 1 1 1 1\n" + iblank + "\n";
}

}  // namespace

TEST(Plot3dHostile, FortranRepeatCountsStillRead) {
  const Plot3dGrid g = read_plot3d(write_text("repeats.fmt",
                                              "1\n3*2\n4*0D0 4*1.0d0\n2*0.0 2*1.0 2*0.0 2*1.0\n"
                                              "0.0 1.0 0.0 1.0 0.0 1.0 0.0 1.0\n8*1\n"));
  ASSERT_EQ(g.blocks.size(), 1u);
  EXPECT_EQ(g.blocks[0].dims, (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(g.blocks[0].x[4], 1.0);
  EXPECT_EQ(g.blocks[0].iblank, std::vector<int>(8, 1));
}

// A dozen bytes once asked for 8 TB (std::bad_alloc, or the machine's memory where the count was smaller).
TEST(Plot3dHostile, ARepeatCountBeyondWhatTheFileCanHoldIsRefusedNotExpanded) {
  for (const std::string count : {"999999999999", "99999999999999999999999"}) {
    const fs::path f = write_text("huge_repeat.fmt", "1\n2 2 2\n" + count + "*0.0\n");
    const std::string e = read_error(f);
    EXPECT_NE(e.find(f.string()), std::string::npos) << e;
    EXPECT_NE(e.find("repeat count"), std::string::npos) << e;
  }
}

TEST(Plot3dHostile, ARepeatCountWithJunkIsNotANumber) {
  EXPECT_NE(read_error(write_text("junk_repeat.fmt", "1\n2 2 2\n3x*0.0\n")).find("is not a number"),
            std::string::npos);
}

// An iblank of 1e300 or inf passed the integer check and was converted to int: undefined behaviour (in
// practice INT_MIN, a fringe point the file never meant).
TEST(Plot3dHostile, AnIblankOutsideTheIntegersIsRefused) {
  for (const std::string bad : {"1e300", "-1e300", "inf", "nan"}) {
    const std::string e = read_error(write_text("iblank.fmt", one_cell("1 1 1 1 1 1 1 " + bad)));
    EXPECT_NE(e.find("iblank value"), std::string::npos) << bad << ": " << e;
  }
  EXPECT_EQ(read_plot3d(write_text("iblank_ok.fmt", one_cell("1 1 1 1 -2147483648 2147483647 0 1")))
                .blocks[0]
                .iblank[5],
            2147483647);
}

// A directory opens as a stream, then threw std::ios_base::failure ("internal error") on the first read.
TEST(Plot3dHostile, ADirectoryIsRefusedAsNotAGridFile) {
  const fs::path dir = write_text("x.fmt", "").parent_path() / "a_directory.xyz";
  fs::create_directories(dir);
  const std::string e = read_error(dir);
  EXPECT_NE(e.find(dir.string() + ": is a directory, expected a grid file"), std::string::npos) << e;
}
