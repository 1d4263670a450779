#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "case/aero_table_csv.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"

using namespace freeflight;
namespace fs = std::filesystem;

namespace {

const fs::path data_dir = fs::path(FREEFLIGHT_SOURCE_DIR) / "tests" / "case" / "data";
constexpr double deg = constants::deg;

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "ff_test_aero_table_csv";
  fs::create_directories(dir);
  const fs::path f = dir / name;
  std::ofstream(f) << text;
  return f;
}

// Reads `text` as a coefficient file and returns the InputError message ("" when it was accepted).
std::string error_of(const std::string& name, const std::string& text) {
  const fs::path f = write_file(name, text);
  try {
    deck::read_aero_table(f);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

}  // namespace

TEST(AeroTableCsv, ReadsAxisymmetricTableWithCommentsAndSpaces) {
  const motion::AeroTable t = deck::read_aero_table(data_dir / "aero_table_axisymmetric.csv");
  ASSERT_EQ(t.mach.size(), 3u);
  ASSERT_EQ(t.alpha_total.size(), 4u);
  EXPECT_EQ(t.mach[1], 0.9);
  EXPECT_EQ(t.alpha_total[2], 10 * deg);
  EXPECT_EQ(t.at(2, 3).CN, 1.3);
  EXPECT_EQ(t.at(1, 1).Cm, -0.2);
  EXPECT_EQ(t.at(0, 2).CY, 0.0);  // left out: zero
  EXPECT_TRUE(t.damping.empty());
  // The file's values follow bilinear laws, so interpolation between its rows is exact (round-off only:
  // 1e-12 on O(1) coefficients).
  const motion::AeroCoefficients c = motion::interpolate(t, 0.7, 7.5 * deg);
  EXPECT_NEAR(c.CA, 0.3 + 0.1 * 0.7, 1e-12);
  EXPECT_NEAR(c.CN, 0.05 * 7.5 * (1 + 0.2 * 0.7), 1e-12);
  EXPECT_NEAR(c.Cm, -0.04 * 7.5, 1e-12);
}

TEST(AeroTableCsv, ReadsAllColumnsRadiansAndInlineDamping) {
  const motion::AeroTable t = deck::read_aero_table(data_dir / "aero_table_full_with_damping.csv");
  ASSERT_EQ(t.mach.size(), 2u);
  EXPECT_EQ(t.alpha_total[1], 0.5);  // alpha_rad: taken as is
  EXPECT_EQ(t.at(1, 1).CY, 0.02);
  EXPECT_EQ(t.at(1, 1).Cl, 0.002);
  EXPECT_EQ(t.at(1, 1).Cn, 0.03);
  ASSERT_EQ(t.damping_mach.size(), 2u);
  EXPECT_EQ(t.damping[0].Cmq, -40.0);
  EXPECT_EQ(t.damping[1].Clp, -0.3);
}

TEST(AeroTableCsv, ReadsSeparateDampingFile) {
  const motion::AeroTable t =
      deck::read_aero_table(data_dir / "aero_table_axisymmetric.csv", data_dir / "aero_damping.csv");
  ASSERT_EQ(t.damping_mach.size(), 3u);
  EXPECT_EQ(t.damping[2].Cnr, -40.0);
  EXPECT_NEAR(motion::interpolate_damping(t, 0.75).Cmq, -55.0, 1e-12);
  // Damping in both places is ambiguous.
  EXPECT_THROW(
      deck::read_aero_table(data_dir / "aero_table_full_with_damping.csv", data_dir / "aero_damping.csv"),
      InputError);
}

TEST(AeroTableCsv, ErrorsNameFileLineAndExpectation) {
  const std::string header = "mach,alpha_deg,CA,CN,Cm\n";
  std::string m;

  m = error_of("missing_column.csv", "mach,alpha_deg,CA,Cm\n0.5,0,0.3,0\n");
  EXPECT_CONTAINS(m, "missing_column.csv:1:");
  EXPECT_CONTAINS(m, "missing column 'CN'");

  m = error_of("unknown_column.csv", "mach,alpha_deg,CA,CN,Cm,Cma\n0.5,0,0.3,0,0,0\n");
  EXPECT_CONTAINS(m, "unknown_column.csv:1:");
  EXPECT_CONTAINS(m, "unknown column 'Cma'");

  m = error_of("non_numeric.csv", header + "0.5,0,0.3,0,0\n0.5,5,0.3,abc,0\n");
  EXPECT_CONTAINS(m, "non_numeric.csv:3:");
  EXPECT_CONTAINS(m, "column 'CN': found 'abc', expected a finite number");

  m = error_of("nan.csv", header + "0.5,0,0.3,nan,0\n");
  EXPECT_CONTAINS(m, "nan.csv:2:");

  m = error_of("short_row.csv", header + "0.5,0,0.3,0\n");
  EXPECT_CONTAINS(m, "short_row.csv:2:");
  EXPECT_CONTAINS(m, "found 4 values, expected 5");

  m = error_of("alpha_order.csv", header + "0.5,0,0.3,0,0\n0.5,10,0.3,0.5,-0.4\n0.5,5,0.3,0.2,-0.2\n");
  EXPECT_CONTAINS(m, "alpha_order.csv:4:");
  EXPECT_CONTAINS(m, "strictly increasing angles");

  m = error_of("mach_order.csv", header + "0.9,0,0.3,0,0\n0.9,5,0.3,0.2,0\n0.5,0,0.3,0,0\n0.5,5,0.3,0.2,0\n");
  EXPECT_CONTAINS(m, "mach_order.csv:4:");
  EXPECT_CONTAINS(m, "increasing order");

  // Alpha-major order (all Mach at one angle, then the next angle) is not the documented layout.
  m = error_of("alpha_major.csv",
               header + "0.5,0,0.3,0,0\n0.9,0,0.3,0,0\n0.5,5,0.3,0.2,0\n0.9,5,0.3,0.2,0\n");
  EXPECT_CONTAINS(m, "alpha_major.csv:4:");

  m = error_of(
      "missing_point.csv",
      header + "0.5,0,0.3,0,0\n0.5,5,0.3,0.2,0\n0.5,10,0.3,0.4,0\n0.9,0,0.3,0,0\n0.9,10,0.3,0.4,0\n");
  EXPECT_CONTAINS(m, "missing_point.csv:6:");
  EXPECT_CONTAINS(m, "non-rectangular grid");

  m = error_of("short_group.csv", header + "0.5,0,0.3,0,0\n0.5,5,0.3,0.2,0\n0.9,0,0.3,0,0\n1.2,0,0.3,0,0\n");
  EXPECT_CONTAINS(m, "short_group.csv:4:");
  EXPECT_CONTAINS(m, "non-rectangular grid");

  m = error_of("short_last_group.csv", header + "0.5,0,0.3,0,0\n0.5,5,0.3,0.2,0\n0.9,0,0.3,0,0\n");
  EXPECT_CONTAINS(m, "short_last_group.csv:4:");  // reported at the end of the file
  EXPECT_CONTAINS(m, "non-rectangular grid");

  m = error_of("extra_point.csv", header + "0.5,0,0.3,0,0\n0.9,0,0.3,0,0\n0.9,5,0.3,0.2,0\n");
  EXPECT_CONTAINS(m, "extra_point.csv:4:");
  EXPECT_CONTAINS(m, "more angles");

  m = error_of("negative_alpha.csv", header + "0.5,-5,0.3,0,0\n");
  EXPECT_CONTAINS(m, "negative_alpha.csv:2:");
  EXPECT_CONTAINS(m, "0 to 180");

  m = error_of("empty.csv", "# only a comment\n");
  EXPECT_CONTAINS(m, "empty.csv:");
  EXPECT_CONTAINS(m, "expected a header");

  m = error_of("no_rows.csv", header);
  EXPECT_CONTAINS(m, "no data rows");

  m = error_of(
      "damping_varies.csv",
      "mach,alpha_deg,CA,CN,Cm,Clp,Cmq,Cnr\n0.5,0,0.3,0,0,-0.1,-40,-40\n0.5,5,0.3,0.2,0,-0.1,-41,-40\n");
  EXPECT_CONTAINS(m, "damping_varies.csv:3:");
  EXPECT_CONTAINS(m, "depends on Mach only");

  m = error_of("partial_damping.csv", "mach,alpha_deg,CA,CN,Cm,Cmq\n0.5,0,0.3,0,0,-40\n");
  EXPECT_CONTAINS(m, "partial_damping.csv:1:");

  m = error_of("no_such_file_dir/x.csv", "");
  EXPECT_FALSE(m.empty());

  // Well-formed: accepted (so the checks above fail for their stated reason, not any file).
  EXPECT_EQ(
      error_of("good.csv", header + "0.5,0,0.3,0,0\n0.5,5,0.3,0.2,-0.1\n0.9,0,0.3,0,0\n0.9,5,0.3,0.2,-0.1\n"),
      "");
}

TEST(AeroTableCsv, DampingFileErrors) {
  motion::AeroTable t;
  const auto damping_error = [&](const std::string& name, const std::string& text) -> std::string {
    try {
      deck::read_aero_damping(write_file(name, text), t);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  std::string m = damping_error("d_order.csv", "mach,Clp,Cmq,Cnr\n1.0,-0.1,-40,-40\n0.5,-0.1,-40,-40\n");
  EXPECT_CONTAINS(m, "d_order.csv:3:");
  EXPECT_CONTAINS(m, "strictly increasing Mach");
  m = damping_error("d_missing.csv", "mach,Clp,Cmq\n1.0,-0.1,-40\n");
  EXPECT_CONTAINS(m, "d_missing.csv:1:");
  EXPECT_CONTAINS(m, "missing column 'Cnr'");
  m = damping_error("d_text.csv", "mach,Clp,Cmq,Cnr\n1.0,-0.1,x,-40\n");
  EXPECT_CONTAINS(m, "d_text.csv:2:");
  EXPECT_EQ(damping_error("d_good.csv", "mach,Clp,Cmq,Cnr\r\n1.0,-0.1,-40,-40\r\n"), "");  // CRLF is fine
  EXPECT_EQ(t.damping.size(), 1u);
}
