// The Fortran record writer of the Plot3D q file (io/fortran_records.hpp): each record framed by its byte
// count before and after, as Fortran unformatted sequential files are; a full disk is a WriteError.
#include "io/fortran_records.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.hpp"

namespace freeflight::io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t u32_at(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

TEST(FortranRecords, EachRecordIsFramedByItsByteCount) {
  const fs::path file = fs::temp_directory_path() / "ff_test_fortran_records.bin";
  FortranRecordFile f(file);
  f.record(std::vector<std::int32_t>{3});
  f.record(std::vector<double>{1.5, -2.0});
  f.record(std::vector<double>{});
  f.close();
  const std::string s = slurp(file);
  ASSERT_EQ(s.size(), (4 + 4 + 4) + (4 + 16 + 4) + (4 + 0 + 4));
  EXPECT_EQ(u32_at(s, 0), 4u);
  EXPECT_EQ(u32_at(s, 4), 3u);
  EXPECT_EQ(u32_at(s, 8), 4u);
  EXPECT_EQ(u32_at(s, 12), 16u);
  double v[2];
  std::memcpy(v, s.data() + 16, 16);
  EXPECT_EQ(v[0], 1.5);
  EXPECT_EQ(v[1], -2.0);
  EXPECT_EQ(u32_at(s, 32), 16u);
  EXPECT_EQ(u32_at(s, 36), 0u);
  EXPECT_EQ(u32_at(s, 40), 0u);
  fs::remove(file);
}

TEST(FortranRecords, AFullDiskIsAWriteError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  EXPECT_THROW(
      {
        FortranRecordFile f("/dev/full");
        f.record(std::vector<double>(100000, 1.0));
        f.close();
      },
      WriteError);
}

}  // namespace
}  // namespace freeflight::io
