// The regression tier's comparison (field_compare.hpp, solution_file.hpp): the reader against the io
// layer's writer, the tolerance rule and its worst point, and every stored reference perturbed - by
// round-off (must pass) and by a small physical change (must fail) - with its case's own tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <utility>

#include "case_tolerances.hpp"
#include "core/error.hpp"
#include "core/ghosted_array.hpp"
#include "field_compare.hpp"
#include "io/plot3d_solution.hpp"
#include "solution_file.hpp"

namespace freeflight::regression {

// gtest names a case by its name (found by argument-dependent lookup, so outside the unnamed namespace).
void PrintTo(const CaseTolerance& c, std::ostream* os) { *os << c.name; }

namespace {

namespace fs = std::filesystem;

// A one-block file of 5 variables on 3 x 2 x 2 points: value(v, m) = 1 + v + m / 10.
SolutionFile small_file() {
  SolutionFile f;
  SolutionBlock b;
  b.dims = {3, 2, 2};
  b.variables = 5;
  for (int v = 0; v < 5; ++v)
    for (std::size_t m = 0; m < b.points(); ++m) b.values.push_back(1.0 + v + double(m) / 10.0);
  f.blocks.push_back(b);
  return f;
}

TEST(SolutionFile, ReadsWhatTheIoLayerWrites) {
  const fs::path file = fs::temp_directory_path() / "regression_roundtrip.f";
  GhostedArray<double> a({4, 3, 2}, 2, 3), b({2, 2, 1}, 1, 3);
  for_each_index(IndexBox{{0, 0, 0}, {4, 3, 2}}, [&](int i, int j, int k) {
    for (int c = 0; c < 3; ++c) a(i, j, k, c) = 100 * c + i + 10 * j + 0.5 * k;
  });
  for_each_index(IndexBox{{0, 0, 0}, {2, 2, 1}}, [&](int i, int j, int k) {
    for (int c = 0; c < 3; ++c) b(i, j, k, c) = -1.0 - c - i - j - k;
  });
  const io::Plot3dFunctionBlock blocks[] = {{{4, 3, 2}, std::as_const(a).view()},
                                            {{2, 2, 1}, std::as_const(b).view()}};
  io::write_plot3d_function(file, blocks, {});
  const SolutionFile f = read_solution_file(file);
  ASSERT_EQ(f.blocks.size(), 2u);
  EXPECT_FALSE(f.q_file);
  EXPECT_EQ(f.blocks[0].dims, (std::array<int, 3>{4, 3, 2}));
  EXPECT_EQ(f.blocks[0].variables, 3);
  // Point m = i + 4 (j + 3 k), i fastest; exact: the file holds the doubles themselves.
  EXPECT_EQ(f.blocks[0].at(2, 3 + 4 * (2 + 3 * 1)), 200 + 3 + 20 + 0.5);
  EXPECT_EQ(f.blocks[1].at(1, 1 + 2 * 1), -1.0 - 1 - 1 - 1);
  // A truncated copy is refused, naming the file.
  const std::uintmax_t size = fs::file_size(file);
  fs::resize_file(file, size - 8);
  EXPECT_THROW(read_solution_file(file), InputError);
  fs::remove(file);
}

TEST(FieldCompare, PassesAtTheToleranceAndFailsJustAbove) {
  const SolutionFile ref = small_file();
  const Tolerance tol{1e-6, 1e-6};
  SolutionFile run = ref;
  const FieldComparison same = compare_fields(run, ref, tol);
  EXPECT_TRUE(same.pass);
  EXPECT_EQ(same.compared, 5u * 12u);
  EXPECT_EQ(same.worst.ratio, 0.0);
  // Variable 4 (E, values 5.0 to 6.1), point m = 7 = (1, 0, 1): allowed atol * 6.1 + rtol * |b|.
  const double b = ref.blocks[0].at(4, 7);
  const double allowed = 1e-6 * 6.1 + 1e-6 * b;
  run.blocks[0].values[4 * 12 + 7] = b + 0.99 * allowed;
  EXPECT_TRUE(compare_fields(run, ref, tol).pass);
  run.blocks[0].values[4 * 12 + 7] = b + 1.01 * allowed;
  const FieldComparison c = compare_fields(run, ref, tol);
  EXPECT_FALSE(c.pass);
  EXPECT_EQ(c.failed, 1u);
  EXPECT_EQ(c.worst.block, 0);
  EXPECT_EQ(c.worst.ijk, (std::array<int, 3>{1, 0, 1}));
  EXPECT_EQ(c.worst.variable, 4);
  EXPECT_NEAR(c.worst.ratio, 1.01, 1e-6);  // the ratio itself is rounded: 1e-6 of it
  EXPECT_NE(describe(c, {"rho", "mx", "my", "mz", "E"}).find("FAIL fields: 1 of 60 values"),
            std::string::npos);
  EXPECT_NE(describe(c, {"rho", "mx", "my", "mz", "E"}).find("block 1 (i, j, k) = (2, 1, 2) E"),
            std::string::npos);
}

TEST(FieldCompare, NanFailsAndHolesAreSkipped) {
  const SolutionFile ref = small_file();
  SolutionFile run = ref;
  run.blocks[0].values[5] = std::numeric_limits<double>::quiet_NaN();
  const FieldComparison c = compare_fields(run, ref, {1e-6, 1e-6});
  EXPECT_FALSE(c.pass);
  EXPECT_TRUE(std::isinf(c.worst.ratio));
  std::vector<std::vector<bool>> skip(1, std::vector<bool>(12, false));
  skip[0][5] = true;  // point 5 is a hole in the reference: not compared
  EXPECT_TRUE(compare_fields(run, ref, {1e-6, 1e-6}, skip).pass);
}

TEST(FieldCompare, MomentumComponentsShareOneScale) {
  SolutionFile ref = small_file();
  for (std::size_t m = 0; m < 12; ++m) ref.blocks[0].values[3 * 12 + m] = 0.0;  // w = 0: a 2-D flow
  SolutionFile run = ref;
  run.blocks[0].values[3 * 12 + 4] = 1e-15;  // round-off in w: allowed relative to |m|, not to w's own 0
  EXPECT_TRUE(compare_fields(run, ref, {0.0, 1e-12}).pass);
  run.blocks[0].values[3 * 12 + 4] = 1e-9;  // but not much more
  EXPECT_FALSE(compare_fields(run, ref, {0.0, 1e-12}).pass);
}

TEST(FieldCompare, RefusesFilesOfOtherShapes) {
  const SolutionFile ref = small_file();
  SolutionFile run = ref;
  run.blocks[0].dims = {2, 3, 2};
  EXPECT_THROW(compare_fields(run, ref, {1e-6, 1e-6}), InputError);
  run = ref;
  run.blocks.push_back(ref.blocks[0]);
  EXPECT_THROW(compare_fields(run, ref, {1e-6, 1e-6}), InputError);
}

// Every stored reference with its case's tolerances: the same field changed by round-off in every value
// (a relative 1e-13, hundreds of ulp: more than a reordered sum or a vectorised kernel changes a
// converged value) passes; a bump of one cell's energy (1e-4 of it for the flows, whose answers a
// limiter change moves by 1e-2; 1e-10 for the free stream, whose verification bound is 1e-12) fails and
// is found as the worst point.
class StoredReference : public testing::TestWithParam<CaseTolerance> {};

TEST_P(StoredReference, PassesRoundOffAndFailsABump) {
  const CaseTolerance& c = GetParam();
  const fs::path dir = fs::path(REGRESSION_REFERENCE_DIR) / std::string(c.name);
  const fs::path file = fs::exists(dir / "final.q") ? dir / "final.q" : dir / "final.f";
  ASSERT_TRUE(fs::exists(file)) << file << ": make regression-refs writes it";
  const SolutionFile ref = read_solution_file(file);
  ASSERT_FALSE(ref.blocks.empty());
  ASSERT_EQ(ref.blocks[0].variables, 5);

  SolutionFile noisy = ref;
  std::size_t n = 0;
  for (SolutionBlock& b : noisy.blocks)
    for (double& v : b.values) v *= 1.0 + ((n++ % 7) - 3.0) / 3.0 * 1e-13;  // deterministic, +-1e-13
  const FieldComparison pass = compare_fields(noisy, ref, c.field);
  EXPECT_TRUE(pass.pass) << describe(pass, {});

  // The cell of the largest energy in the last block (the shock's high-pressure side, a stagnation point).
  SolutionFile bumped = ref;
  SolutionBlock& b = bumped.blocks.back();
  std::size_t at = 0;
  for (std::size_t m = 0; m < b.points(); ++m)
    if (b.at(4, m) > b.at(4, at)) at = m;
  const double bump = c.name == "freestream" ? 1e-10 : 1e-4;
  b.values[4 * b.points() + at] *= 1.0 + bump;
  const FieldComparison fail = compare_fields(bumped, ref, c.field);
  EXPECT_FALSE(fail.pass) << describe(fail, {});
  EXPECT_EQ(fail.failed, 1u);
  EXPECT_EQ(fail.worst.block, int(bumped.blocks.size()) - 1);
  EXPECT_EQ(fail.worst.variable, 4);
}

INSTANTIATE_TEST_SUITE_P(Cases, StoredReference, testing::ValuesIn(case_tolerances),
                         [](const testing::TestParamInfo<CaseTolerance>& i) {
                           return std::string(i.param.name);
                         });

}  // namespace
}  // namespace freeflight::regression
