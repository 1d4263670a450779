#include <gtest/gtest.h>

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "grid/generators.hpp"
#include "grid/plot3d.hpp"

using namespace freeflight;
using namespace freeflight::grid;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / fmt::format("ff_test_plot3d_{}", ::getpid());
  fs::create_directories(d);
  return d;
}

// Two blocks of different sizes; coordinates are multiples of 1/8 below 2^10, exact in single precision.
std::vector<Plot3dGridBlock> sample_blocks() {
  std::vector<Plot3dGridBlock> out;
  for (auto dims : {std::array<int, 3>{3, 2, 4}, std::array<int, 3>{2, 5, 2}}) {
    Plot3dGridBlock b;
    b.dims = dims;
    const int n = dims[0] * dims[1] * dims[2];
    for (int m = 0; m < n; ++m) {
      b.x.push_back(0.125 * m + dims[0]);
      b.y.push_back(-0.5 * m);
      b.z.push_back(0.25 * (m % 7) + 1000.0);
      b.iblank.push_back(m % 3 == 0 ? 0 : (m % 3 == 1 ? 1 : -2));
    }
    out.push_back(b);
  }
  return out;
}

std::vector<unsigned char> slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void dump(const fs::path& f, const std::vector<unsigned char>& b) {
  std::ofstream out(f, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

std::string read_error(const fs::path& f) {
  try {
    read_plot3d(f);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(Plot3d, EveryVariantRoundTripsExactly) {
  const fs::path dir = temp_dir();
  const auto all = sample_blocks();
  int count = 0;
  for (auto enc : {Plot3dEncoding::ascii, Plot3dEncoding::binary})
    for (bool markers : {true, false})
      for (auto order : {ByteOrder::little, ByteOrder::big})
        for (auto prec : {Plot3dPrecision::single, Plot3dPrecision::double_precision})
          for (bool multi : {true, false})
            for (bool iblank : {true, false}) {
              if (enc == Plot3dEncoding::ascii &&
                  (!markers || order == ByteOrder::big || prec == Plot3dPrecision::single))
                continue;  // those options mean nothing for ASCII
              Plot3dFormat f{enc, markers, order, prec, multi, iblank};
              if (enc == Plot3dEncoding::ascii) f.record_markers = false;
              std::vector<Plot3dGridBlock> blocks(all.begin(), all.begin() + (multi ? 2 : 1));
              if (!iblank)
                for (auto& b : blocks) b.iblank.clear();
              const fs::path file = dir / fmt::format("v{}.xyz", count++);
              write_plot3d(file, blocks, f);
              const Plot3dGrid g = read_plot3d(file);
              SCOPED_TRACE(describe(f));
              EXPECT_EQ(g.format, f) << describe(g.format);
              ASSERT_EQ(g.blocks.size(), blocks.size());
              for (std::size_t n = 0; n < blocks.size(); ++n) {
                EXPECT_EQ(g.blocks[n].dims, blocks[n].dims);
                EXPECT_EQ(g.blocks[n].x, blocks[n].x);  // exact: values are representable in every variant
                EXPECT_EQ(g.blocks[n].y, blocks[n].y);
                EXPECT_EQ(g.blocks[n].z, blocks[n].z);
                EXPECT_EQ(g.blocks[n].iblank, blocks[n].iblank);
              }
            }
  EXPECT_EQ(count, 4 + 32);  // ASCII: multi x iblank; binary: 2^5
  fs::remove_all(dir);
}

TEST(Plot3d, DoublePrecisionAsciiKeepsEveryBit) {
  const fs::path dir = temp_dir();
  Plot3dGridBlock b;
  b.dims = {2, 2, 2};
  for (int m = 0; m < 8; ++m) {
    b.x.push_back(std::sqrt(2.0) * m + 1e-300);
    b.y.push_back(std::exp(-m) * 1e20);
    b.z.push_back(-1.0 / 3.0 * m);
  }
  Plot3dFormat f;
  f.encoding = Plot3dEncoding::ascii;
  f.record_markers = false;
  write_plot3d(dir / "a.xyz", std::span(&b, 1), f);
  const auto g = read_plot3d(dir / "a.xyz");
  EXPECT_EQ(g.blocks[0].x, b.x);
  EXPECT_EQ(g.blocks[0].y, b.y);
  EXPECT_EQ(g.blocks[0].z, b.z);
  fs::remove_all(dir);
}

TEST(Plot3d, HandMadeBigEndianRecordFile) {
  // A single-grid 2 x 2 x 2 double-precision file with Fortran records, big-endian, byte by byte.
  std::vector<unsigned char> b;
  auto be32 = [&](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) b.push_back((v >> s) & 0xff);
  };
  auto be64 = [&](double d) {
    std::uint64_t v;
    std::memcpy(&v, &d, 8);
    for (int s = 56; s >= 0; s -= 8) b.push_back((v >> s) & 0xff);
  };
  be32(12);
  be32(2);
  be32(2);
  be32(2);
  be32(12);
  be32(3 * 8 * 8);
  for (int c = 0; c < 3; ++c)
    for (int m = 0; m < 8; ++m) be64(c == 0 ? (m & 1) : c == 1 ? ((m >> 1) & 1) * 2.0 : ((m >> 2) & 1) * 0.5);
  be32(3 * 8 * 8);
  const fs::path dir = temp_dir();
  dump(dir / "be.x", b);
  const auto g = read_plot3d(dir / "be.x");
  EXPECT_EQ(g.format.byte_order, ByteOrder::big);
  EXPECT_TRUE(g.format.record_markers);
  EXPECT_FALSE(g.format.multi_grid);
  EXPECT_FALSE(g.format.iblank);
  EXPECT_EQ(g.format.precision, Plot3dPrecision::double_precision);
  ASSERT_EQ(g.blocks.size(), 1u);
  EXPECT_EQ(g.blocks[0].x, (std::vector<double>{0, 1, 0, 1, 0, 1, 0, 1}));
  EXPECT_EQ(g.blocks[0].y, (std::vector<double>{0, 0, 2, 2, 0, 0, 2, 2}));
  EXPECT_EQ(g.blocks[0].z, (std::vector<double>{0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5}));
  // ... and as a block: one cell of volume 1 x 2 x 0.5, named after the file.
  const auto blocks = read_plot3d_grid(dir / "be.x", 3);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].name(), "be-1");
  EXPECT_EQ(blocks[0].index(), 3);
  EXPECT_EQ(blocks[0].cells(), (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(blocks[0].vertex(1, 1, 1), (Vec3{1, 2, 0.5}));
  EXPECT_EQ(blocks[0].vertex(-1, 0, 0), (Vec3{-1, 0, 0}));  // ghosts extrapolated

  // Hand-made ASCII single-grid file with Fortran D exponents and a repeat count.
  std::ofstream(dir / "h.fmt") << " 2 2 2\n 0.0D0 1.0D0 0.0 1.0 0 1 0 1\n 4*0.0 4*2.0\n 4*0.0 4*0.5d+00\n";
  const auto h = read_plot3d(dir / "h.fmt");
  EXPECT_EQ(h.format.encoding, Plot3dEncoding::ascii);
  EXPECT_EQ(h.blocks[0].x, g.blocks[0].x);
  EXPECT_EQ(h.blocks[0].z, g.blocks[0].z);
  EXPECT_EQ(h.blocks[0].y, (std::vector<double>{0, 0, 0, 0, 2, 2, 2, 2}));
  fs::remove_all(dir);
}

TEST(Plot3d, BadFilesAreRefusedNamingFileAndProblem) {
  const fs::path dir = temp_dir();
  const auto blocks = sample_blocks();
  const fs::path f = dir / "good.xyz";
  write_plot3d(f, blocks, Plot3dFormat{});  // binary, records, little-endian, double, multi
  const auto good = slurp(f);

  auto truncated = good;
  truncated.resize(good.size() - 9);
  dump(dir / "trunc.xyz", truncated);
  const std::string t = read_error(dir / "trunc.xyz");
  EXPECT_NE(t.find("trunc.xyz"), std::string::npos) << t;
  EXPECT_NE(t.find("bad record marker"), std::string::npos) << t;  // the last record's length overruns

  auto marker = good;
  marker[good.size() - 1] ^= 0x01;  // the very last trailing marker (little-endian high byte)
  marker[good.size() - 4] ^= 0x10;
  dump(dir / "marker.xyz", marker);
  const std::string m = read_error(dir / "marker.xyz");
  EXPECT_NE(m.find("bad record marker"), std::string::npos) << m;
  EXPECT_NE(m.find("does not match"), std::string::npos) << m;

  auto dims = good;
  std::memset(dims.data() + 12 + 4, 0, 4);  // first block's ni = 0 (after [4][nb][4][36])
  dump(dir / "dims.xyz", dims);
  const std::string d = read_error(dir / "dims.xyz");
  EXPECT_NE(d.find("bad dims of block 1"), std::string::npos) << d;

  // A raw stream cut short matches no layout.
  write_plot3d(dir / "raw.xyz", blocks, Plot3dFormat{.record_markers = false});
  auto raw = slurp(dir / "raw.xyz");
  raw.resize(raw.size() - 8);
  dump(dir / "raw.xyz", raw);
  const std::string r = read_error(dir / "raw.xyz");
  EXPECT_NE(r.find("truncated"), std::string::npos) << r;
  EXPECT_NE(r.find("raw.xyz"), std::string::npos) << r;

  std::ofstream(dir / "short.fmt") << "1\n2 2 2\n0 1 0 1 0 1 0 1\n";
  const std::string a = read_error(dir / "short.fmt");
  EXPECT_NE(a.find("ASCII"), std::string::npos) << a;
  std::ofstream(dir / "word.fmt") << "1\n2 2 2\n0 one\n";
  EXPECT_NE(read_error(dir / "word.fmt").find("'one' is not a number"), std::string::npos);
  EXPECT_NE(read_error(dir / "missing.xyz").find("cannot be opened"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Plot3d, StructuredBlocksRoundTripWithIblank) {
  const fs::path dir = temp_dir();
  BoxParams p;
  p.cells = {4, 3, 5};
  p.clustering[0] = {ClusterEnd::both, 0.1};
  StructuredBlock a = make_box(p);
  // A 2 x 2 x 2 hole: its one inner vertex is blanked in the file, which marks exactly these 8 cells.
  for (int k = 1; k < 3; ++k)
    for (int j = 1; j < 3; ++j)
      for (int i = 1; i < 3; ++i) a.iblank()(i, j, k) = iblank_hole;
  p.name = "second";
  p.cells = {2, 2, 2};
  p.clustering[0] = {};
  StructuredBlock b = make_box(p);
  b.iblank()(1, 1, 1) = iblank_fringe;
  const std::vector<StructuredBlock> in{a, b};
  write_plot3d_grid(dir / "two.x", in, Plot3dFormat{.byte_order = ByteOrder::big, .iblank = true});
  const auto out = read_plot3d_grid(dir / "two.x");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].index(), 1);
  EXPECT_EQ(out[1].name(), "two-2");
  EXPECT_EQ(out[1].source(), (dir / "two.x").string());
  for (std::size_t n = 0; n < 2; ++n) {
    ASSERT_EQ(out[n].cells(), in[n].cells());
    for_each_index(in[n].vertices().layout().with_ghosts(),
                   [&](int i, int j, int k) { EXPECT_EQ(out[n].vertex(i, j, k), in[n].vertex(i, j, k)); });
  }
  for_each_index(a.cell_box(),
                 [&](int i, int j, int k) { EXPECT_EQ(out[0].iblank()(i, j, k), a.iblank()(i, j, k)); });
  // Block 2: its fringe cell is the corner cell, alone at the corner vertex (2, 2, 2), which is -1 in the
  // file and marks exactly that cell again; the other 7 cells stay active.
  for_each_index(b.cell_box(), [&](int i, int j, int k) {
    EXPECT_EQ(out[1].iblank()(i, j, k), (i == 1 && j == 1 && k == 1) ? iblank_fringe : iblank_active);
  });
  // A fringe cell in the middle of a block shares every vertex with active cells: vertex iblank cannot
  // hold it and it reads back active (the documented loss of docs/plot3d.md).
  StructuredBlock c = make_box(BoxParams{.cells = {3, 3, 3}});
  c.iblank()(1, 1, 1) = iblank_fringe;
  write_plot3d_grid(dir / "mid.x", std::span(&c, 1), Plot3dFormat{.iblank = true});
  EXPECT_EQ(read_plot3d_grid(dir / "mid.x")[0].iblank()(1, 1, 1), iblank_active);
  fs::remove_all(dir);
}

TEST(Plot3d, LeftHandedFileIsRefusedNamingIt) {
  const fs::path dir = temp_dir();
  Plot3dGridBlock b;
  b.dims = {2, 2, 2};
  for (int m = 0; m < 8; ++m) {
    b.x.push_back(m & 1);
    b.y.push_back((m >> 1) & 1);
    b.z.push_back(-((m >> 2) & 1));
  }
  write_plot3d(dir / "lh.xyz", std::span(&b, 1), Plot3dFormat{});
  try {
    read_plot3d_grid(dir / "lh.xyz");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("lh.xyz"), std::string::npos) << msg;
    EXPECT_NE(msg.find("left-handed"), std::string::npos) << msg;
    EXPECT_NE(msg.find("block 1"), std::string::npos) << msg;
  }
  fs::remove_all(dir);
}
