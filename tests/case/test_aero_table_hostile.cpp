// Aero tables made to break the reader (found by reading it for the aero_table fuzz target,
// fuzz/README.md): each is refused with a located InputError, never another exception.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "case/aero_table_csv.hpp"
#include "core/error.hpp"

using namespace freeflight;
namespace fs = std::filesystem;

namespace {

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "ff_test_aero_table_hostile";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace

// 115.21679515892671 and 115.21679515892673 deg are adjacent doubles, increasing as written, that become
// the same double in radians: the table's own invariant check then threw std::invalid_argument past the
// reader (an "internal error" for the user) instead of a message at the line.
TEST(AeroTableHostile, AnglesThatCollapseInRadiansAreRefusedAtTheirLine) {
  const fs::path f = write_file("collapse.csv",
                                "mach,alpha_deg,CA,CN,Cm\n"
                                "0.5,115.21679515892671,0.3,0.1,0.0\n"
                                "0.5,115.21679515892673,0.3,0.2,0.0\n");
  try {
    (void)deck::read_aero_table(f);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(f.string() + ":3:"), std::string::npos) << m;
    EXPECT_NE(m.find("radians"), std::string::npos) << m;
  }
}
