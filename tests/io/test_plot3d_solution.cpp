#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "core/error.hpp"
#include "io/plot3d_solution.hpp"

using namespace freeflight;
using namespace freeflight::io;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("ff_test_p3q_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::vector<unsigned char> slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Reads big-endian values one after another.
struct BigEndianReader {
  const std::vector<unsigned char>& b;
  std::size_t p = 0;
  std::int32_t i32() {
    const auto v = load_value<std::int32_t>(b.data() + p, ByteOrder::big);
    p += 4;
    return v;
  }
  double f64() {
    const auto v = load_value<double>(b.data() + p, ByteOrder::big);
    p += 8;
    return v;
  }
};

// A linear field of the cell index, ghosts included: q_m = m + 0.5 i - 0.25 j + 2 k (at cell centres).
double linear(int m, double i, double j, double k) { return m + 0.5 * i - 0.25 * j + 2 * k; }

GhostedArray<double> linear_q(std::array<int, 3> cells) {
  GhostedArray<double> q(cells, 2, 5, 0.0);
  for_each_index(q.layout().with_ghosts(), [&](int i, int j, int k) {
    for (int m = 0; m < 5; ++m) q(i, j, k, m) = linear(m, i, j, k);
  });
  return q;
}

}  // namespace

TEST(Plot3dSolution, QFileHoldsVertexAveragesInFortranRecords) {
  const fs::path dir = temp_dir();
  const std::array<int, 3> cells{3, 2, 2};
  const auto q = linear_q(cells);
  const Plot3dQBlock blk{cells, q.view(), {}, {2.0, 1.5, 0.0, 12.5}};
  write_plot3d_q(dir / "f.q", std::span(&blk, 1), {.byte_order = ByteOrder::big});
  const auto bytes = slurp(dir / "f.q");
  BigEndianReader r{bytes};
  EXPECT_EQ(r.i32(), 4);
  EXPECT_EQ(r.i32(), 1);
  EXPECT_EQ(r.i32(), 4);
  EXPECT_EQ(r.i32(), 12);
  EXPECT_EQ(r.i32(), 4);  // vertex dims
  EXPECT_EQ(r.i32(), 3);
  EXPECT_EQ(r.i32(), 3);
  EXPECT_EQ(r.i32(), 12);
  EXPECT_EQ(r.i32(), 32);
  EXPECT_EQ(r.f64(), 2.0);
  EXPECT_EQ(r.f64(), 1.5);
  EXPECT_EQ(r.f64(), 0.0);
  EXPECT_EQ(r.f64(), 12.5);
  EXPECT_EQ(r.i32(), 32);
  const int nv = 4 * 3 * 3;
  EXPECT_EQ(r.i32(), 5 * nv * 8);
  for (int m = 0; m < 5; ++m)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i)
          // The mean of a linear field over the 8 cells around vertex (i,j,k), whose centres average to
          // index point (i-1/2, j-1/2, k-1/2): exact up to the rounding of 8 additions of small dyadics.
          EXPECT_NEAR(r.f64(), linear(m, i - 0.5, j - 0.5, k - 0.5), 1e-14);
  EXPECT_EQ(r.i32(), 5 * nv * 8);
  EXPECT_EQ(r.p, bytes.size());
  fs::remove_all(dir);
}

TEST(Plot3dSolution, HoleCellsAreLeftOutOfTheAverage) {
  const std::array<int, 3> cells{2, 2, 2};
  auto q = linear_q(cells);
  GhostedArray<int> ib(cells, 2, 1, 1);
  ib(0, 0, 0) = 0;
  for (int m = 0; m < 5; ++m) q(0, 0, 0, m) = 1e6;  // a hole's stale value must not leak out
  const auto v = vertex_average(Plot3dQBlock{cells, std::as_const(q).view(), std::as_const(ib).view(), {}});
  // Vertex (1,1,1) (index 1 + 3 + 9 = 13) touches the hole and 7 others.
  double expected = 0;
  for (int n = 1; n < 8; ++n) expected += linear(0, n & 1, (n >> 1) & 1, (n >> 2) & 1);
  EXPECT_NEAR(v[0][13], expected / 7, 1e-14);
  EXPECT_LT(v[0][0], 100.0);  // the corner vertex (0,0,0): 7 ghost cells and the hole
}

TEST(Plot3dSolution, AsciiFunctionFileHoldsCellValues) {
  const fs::path dir = temp_dir();
  const std::array<int, 3> cells{2, 1, 3};
  GhostedArray<double> f(cells, 2, 2, 0.0);
  for_each_index(f.layout().interior(), [&](int i, int j, int k) {
    f(i, j, k, 0) = 1.0 / 3.0 + i + 10 * k;
    f(i, j, k, 1) = -j - 0.5;
  });
  const std::vector<Plot3dFunctionBlock> blocks{{cells, std::as_const(f).view()},
                                                {cells, std::as_const(f).view()}};
  write_plot3d_function(dir / "f.f", blocks, {.ascii = true});
  std::ifstream in(dir / "f.f");
  int nb, d[8];
  in >> nb;
  EXPECT_EQ(nb, 2);
  for (int& x : d) in >> x;
  EXPECT_EQ((std::vector<int>(d, d + 8)), (std::vector<int>{2, 1, 3, 2, 2, 1, 3, 2}));
  for (int b = 0; b < 2; ++b)
    for (int m = 0; m < 2; ++m)
      for_each_index(IndexBox{{0, 0, 0}, cells}, [&](int i, int j, int k) {
        double v;
        in >> v;
        EXPECT_EQ(v, f(i, j, k, m));  // 17 significant digits read back exactly
      });
  double extra;
  EXPECT_FALSE(in >> extra);
  fs::remove_all(dir);
}

TEST(Plot3dSolution, BadInputIsRefused) {
  const fs::path dir = temp_dir();
  GhostedArray<double> q({2, 2, 2}, 0, 5, 0.0);  // no ghost layer: vertices on the boundary need one
  const Plot3dQBlock b{{2, 2, 2}, std::as_const(q).view(), {}, {}};
  EXPECT_THROW(write_plot3d_q(dir / "x.q", std::span(&b, 1), {}), RunError);
  const auto good = linear_q({2, 2, 2});
  const std::vector<Plot3dQBlock> two{{{2, 2, 2}, good.view(), {}, {}}, {{2, 2, 2}, good.view(), {}, {}}};
  EXPECT_THROW(write_plot3d_q(dir / "x.q", two, {.multi_grid = false}), RunError);
  fs::remove_all(dir);
}
