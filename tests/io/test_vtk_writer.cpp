#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>

#include "core/error.hpp"
#include "io/vtk_writer.hpp"

using namespace freeflight;
using namespace freeflight::io;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("ff_test_vtk_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The data of the appended array at `offset`: checks its UInt64 byte count and returns the values.
template <class T>
std::vector<T> appended_array(const std::string& file, std::uint64_t offset, std::uint64_t expected_values) {
  const std::size_t start = file.find("<AppendedData encoding=\"raw\">\n   _");
  EXPECT_NE(start, std::string::npos);
  const std::size_t base = file.find('_', start) + 1;
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, file.data() + base + offset, 8);
  EXPECT_EQ(bytes, expected_values * sizeof(T));
  std::vector<T> v(expected_values);
  std::memcpy(v.data(), file.data() + base + offset + 8, bytes);
  return v;
}

std::uint64_t offset_of(const std::string& file, const std::string& name) {
  std::smatch m;
  const std::regex re("Name=\"" + name +
                      "\" NumberOfComponents=\"[0-9]\" format=\"appended\" offset=\"([0-9]+)\"");
  EXPECT_TRUE(std::regex_search(file, m, re)) << name;
  return std::stoull(m[1]);
}

struct Sample {
  std::array<int, 3> cells{3, 2, 2};
  GhostedArray<double> x{{4, 3, 3}, 2, 3, 0.0};
  GhostedArray<double> q{{3, 2, 2}, 2, 5, -99.0};  // ghosts hold -99: must never be written
  GhostedArray<int> ib{{3, 2, 2}, 2, 1, 7};
  Sample() {
    for_each_index(x.layout().interior(), [&](int i, int j, int k) {
      x(i, j, k, 0) = i;
      x(i, j, k, 1) = 10 + j;
      x(i, j, k, 2) = 100 + k;
    });
    for_each_index(q.layout().interior(), [&](int i, int j, int k) {
      for (int c = 0; c < 5; ++c) q(i, j, k, c) = c * 1000 + i + 10 * j + 100 * k;
      ib(i, j, k) = (i + j + k) % 3 - 1;
    });
  }
  VtkBlock block() const {
    return VtkBlock{"ramp <1>",
                    cells,
                    x.view(),
                    ib.view(),
                    {{"density", 1, q.view(), 0}, {"velocity", 3, q.view(), 1}, {"energy", 1, q.view(), 4}}};
  }
};

}  // namespace

TEST(VtkWriter, VtsHeaderAndAppendedDataParseBack) {
  const fs::path dir = temp_dir();
  const Sample s;
  write_vts(dir / "b.vts", s.block(), 2.5);
  const std::string f = slurp(dir / "b.vts");
  EXPECT_EQ(
      f.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"1.0\" byte_order=\"", 0),
      0u);
  EXPECT_NE(f.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(f.find("<StructuredGrid WholeExtent=\"0 3 0 2 0 2\">"), std::string::npos);
  EXPECT_NE(f.find("<Piece Extent=\"0 3 0 2 0 2\">"), std::string::npos);
  EXPECT_NE(f.find("Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">2.5<"), std::string::npos);
  EXPECT_NE(f.find("<DataArray type=\"Int32\" Name=\"iblank\""), std::string::npos);

  const std::uint64_t ncell = 12, npoint = 36;
  // Offsets: each array is 8 bytes of count + its data, in the order written.
  EXPECT_EQ(offset_of(f, "density"), 0u);
  EXPECT_EQ(offset_of(f, "velocity"), 8 + ncell * 8);
  EXPECT_EQ(offset_of(f, "energy"), 2 * 8 + 4 * ncell * 8);
  EXPECT_EQ(offset_of(f, "iblank"), 3 * 8 + 5 * ncell * 8);
  EXPECT_EQ(offset_of(f, "Points"), 4 * 8 + 5 * ncell * 8 + ncell * 4);

  const auto rho = appended_array<double>(f, offset_of(f, "density"), ncell);
  const auto vel = appended_array<double>(f, offset_of(f, "velocity"), 3 * ncell);
  const auto ib = appended_array<std::int32_t>(f, offset_of(f, "iblank"), ncell);
  const auto pts = appended_array<double>(f, offset_of(f, "Points"), 3 * npoint);
  std::size_t m = 0;
  for_each_index(IndexBox{{0, 0, 0}, s.cells}, [&](int i, int j, int k) {
    EXPECT_EQ(rho[m], s.q(i, j, k, 0));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(vel[3 * m + c], s.q(i, j, k, 1 + c));
    EXPECT_EQ(ib[m], s.ib(i, j, k));
    ++m;
  });
  m = 0;
  for_each_index(IndexBox{{0, 0, 0}, {4, 3, 3}}, [&](int i, int j, int k) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(pts[3 * m + c], s.x(i, j, k, c));
    ++m;
  });
  // The file ends right after the last array.
  const std::size_t base = f.find("   _") + 4;
  const std::size_t end = base + offset_of(f, "Points") + 8 + 3 * npoint * 8;
  EXPECT_EQ(f.substr(end), "\n  </AppendedData>\n</VTKFile>\n");
  fs::remove_all(dir);
}

TEST(VtkWriter, MultiblockListsItsBlocks) {
  const fs::path dir = temp_dir();
  const Sample s;
  std::vector<VtkBlock> blocks{s.block(), s.block()};
  blocks[1].name = "second";
  blocks[1].iblank = {};
  const fs::path vtm = write_vtk_multiblock(dir / "out" / "flow_000100.vtm", blocks);
  const std::string f = slurp(vtm);
  EXPECT_NE(f.find("<VTKFile type=\"vtkMultiBlockDataSet\""), std::string::npos);
  EXPECT_NE(f.find("<DataSet index=\"0\" name=\"ramp &lt;1&gt;\" file=\"flow_000100/flow_000100_0.vts\"/>"),
            std::string::npos)
      << f;
  EXPECT_NE(f.find("<DataSet index=\"1\" name=\"second\" file=\"flow_000100/flow_000100_1.vts\"/>"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "flow_000100" / "flow_000100_1.vts"));
  EXPECT_EQ(slurp(dir / "out" / "flow_000100" / "flow_000100_1.vts").find("iblank"), std::string::npos);
  fs::remove_all(dir);
}

TEST(VtkWriter, MismatchedViewsAreRefused) {
  const fs::path dir = temp_dir();
  const Sample s;
  VtkBlock b = s.block();
  b.fields.push_back({"bad", 3, s.q.view(), 3});  // components 3..5 of a 5-component array
  EXPECT_THROW(write_vts(dir / "x.vts", b), RunError);
  b = s.block();
  b.cells = {2, 2, 2};
  EXPECT_THROW(write_vts(dir / "x.vts", b), RunError);
  fs::remove_all(dir);
}
