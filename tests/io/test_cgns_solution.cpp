// CGNS solution files read back with the CGNS library as a post-processor reads them (zones, vertices,
// the CellCenter FlowSolution with its fields and Iblank, the time in BaseIterativeData), checked by
// cgnscheck, and refused or reported when the data do not fit or the file cannot be written.
#include <cgnslib.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "../grid/test_cgns_check.hpp"
#include "core/error.hpp"
#include "io/cgns_solution.hpp"

namespace freeflight::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ff_test_cgns_solution_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A zone of nv vertices on a sheared lattice with a density and a pressure numbered by cell and an iblank
// with one hole and one fringe cell.
struct ZoneData {
  std::array<int, 3> nv;
  std::vector<double> x, y, z, rho, p;
  std::vector<int> iblank;
  CgnsZoneSolution view(const std::string& name) const {
    CgnsZoneSolution s;
    s.name = name;
    s.vertices = nv;
    s.x = x;
    s.y = y;
    s.z = z;
    s.iblank = iblank;
    s.fields = {{"Density", rho, CgnsExponents{1, -3, 0, 0, 0}},
                {"Pressure", p, CgnsExponents{1, -1, -2, 0, 0}}};
    return s;
  }
};

ZoneData zone_data(std::array<int, 3> nv, double x0) {
  ZoneData d;
  d.nv = nv;
  for (int k = 0; k < nv[2]; ++k)
    for (int j = 0; j < nv[1]; ++j)
      for (int i = 0; i < nv[0]; ++i) {
        d.x.push_back(x0 + i + 0.1 * j);
        d.y.push_back(j);
        d.z.push_back(0.5 * k);
      }
  const int nc = (nv[0] - 1) * (nv[1] - 1) * (nv[2] - 1);
  for (int c = 0; c < nc; ++c) {
    d.rho.push_back(1.0 + 0.01 * c);
    d.p.push_back(0.7 + 0.001 * c);
    d.iblank.push_back(c == 1 ? 0 : (c == 2 ? -1 : 1));
  }
  return d;
}

TEST(CgnsSolution, ZonesFieldsIblankAndTimeReadBack) {
  const fs::path file = scratch("roundtrip") / "flow_000012.cgns";
  const ZoneData a = zone_data({4, 3, 2}, 0.0), b = zone_data({3, 3, 3}, 5.0);
  const std::vector<CgnsZoneSolution> zones = {a.view("ramp-1"), b.view("ramp-2")};
  write_cgns_solution(file, zones, 2.5, 12);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));

  int fn = 0;
  ASSERT_EQ(cg_open(file.c_str(), CG_MODE_READ, &fn), CG_OK) << cg_get_error();
  int nzones = 0;
  ASSERT_EQ(cg_nzones(fn, 1, &nzones), CG_OK);
  ASSERT_EQ(nzones, 2);
  for (int z = 1; z <= 2; ++z) {
    const ZoneData& d = z == 1 ? a : b;
    char name[33] = {};
    cgsize_t size[9] = {};
    ASSERT_EQ(cg_zone_read(fn, 1, z, name, size), CG_OK);
    EXPECT_STREQ(name, z == 1 ? "ramp-1" : "ramp-2");
    EXPECT_EQ(size[0], d.nv[0]);
    EXPECT_EQ(size[5], d.nv[2] - 1);
    const std::size_t nv = d.x.size(), nc = d.rho.size();
    cgsize_t vmin[3] = {1, 1, 1}, vmax[3] = {d.nv[0], d.nv[1], d.nv[2]};
    std::vector<double> x(nv);
    ASSERT_EQ(cg_coord_read(fn, 1, z, "CoordinateX", CGNS_ENUMV(RealDouble), vmin, vmax, x.data()), CG_OK);
    EXPECT_EQ(x, d.x);
    int nsols = 0;
    ASSERT_EQ(cg_nsols(fn, 1, z, &nsols), CG_OK);
    ASSERT_EQ(nsols, 1);
    char sname[33] = {};
    CGNS_ENUMT(GridLocation_t) loc{};
    ASSERT_EQ(cg_sol_info(fn, 1, z, 1, sname, &loc), CG_OK);
    EXPECT_STREQ(sname, "FlowSolution");
    EXPECT_EQ(loc, CGNS_ENUMV(CellCenter));
    int nfields = 0;
    ASSERT_EQ(cg_nfields(fn, 1, z, 1, &nfields), CG_OK);
    EXPECT_EQ(nfields, 3);
    cgsize_t cmin[3] = {1, 1, 1}, cmax[3] = {d.nv[0] - 1, d.nv[1] - 1, d.nv[2] - 1};
    std::vector<double> rho(nc);
    ASSERT_EQ(cg_field_read(fn, 1, z, 1, "Density", CGNS_ENUMV(RealDouble), cmin, cmax, rho.data()), CG_OK);
    EXPECT_EQ(rho, d.rho);
    std::vector<int> ib(nc);
    CGNS_ENUMT(DataType_t) type{};
    char fname[33] = {};
    ASSERT_EQ(cg_field_info(fn, 1, z, 1, 3, &type, fname), CG_OK);
    EXPECT_STREQ(fname, "Iblank");
    EXPECT_EQ(type, CGNS_ENUMV(Integer));
    ASSERT_EQ(cg_field_read(fn, 1, z, 1, "Iblank", CGNS_ENUMV(Integer), cmin, cmax, ib.data()), CG_OK);
    EXPECT_EQ(ib, d.iblank);
    // The zone's solution pointer for the base's one step.
    ASSERT_EQ(cg_goto(fn, 1, "Zone_t", z, "ZoneIterativeData_t", 1, "end"), CG_OK);
    char pointer[33] = {};
    ASSERT_EQ(cg_array_read(1, pointer), CG_OK);
    EXPECT_EQ(std::string(pointer).substr(0, 12), "FlowSolution");
  }
  char biter[33] = {};
  int nsteps = 0;
  ASSERT_EQ(cg_biter_read(fn, 1, biter, &nsteps), CG_OK);
  EXPECT_EQ(nsteps, 1);
  ASSERT_EQ(cg_goto(fn, 1, "BaseIterativeData_t", 1, "end"), CG_OK);
  double time = 0.0;
  int iteration = 0;
  int narrays = 0;
  ASSERT_EQ(cg_narrays(&narrays), CG_OK);
  for (int n = 1; n <= narrays; ++n) {
    char aname[33] = {};
    CGNS_ENUMT(DataType_t) type{};
    int dim = 0;
    cgsize_t dims[12] = {};
    ASSERT_EQ(cg_array_info(n, aname, &type, &dim, dims), CG_OK);
    if (std::strcmp(aname, "TimeValues") == 0) {
      ASSERT_EQ(cg_array_read(n, &time), CG_OK);
    } else if (std::strcmp(aname, "IterationValues") == 0) {
      ASSERT_EQ(cg_array_read(n, &iteration), CG_OK);
    }
  }
  EXPECT_EQ(time, 2.5);
  EXPECT_EQ(iteration, 12);
  cg_close(fn);
}

TEST(CgnsSolution, CgnscheckAcceptsTheSolution) {
  if (!test::have_cgnscheck())
    GTEST_SKIP() << "cgnscheck not found (Debian cgns-convert; scripts/install-deps)";
  const fs::path file = scratch("cgnscheck") / "flow.cgns";
  const ZoneData a = zone_data({4, 3, 2}, 0.0), b = zone_data({3, 3, 3}, 5.0);
  const std::vector<CgnsZoneSolution> zones = {a.view("A"), b.view("B")};
  write_cgns_solution(file, zones, 0.0, 0);
  const auto report = test::cgnscheck_report(file);
  ASSERT_TRUE(report);
  int user_names = 0;
  EXPECT_EQ(test::cgnscheck_findings(*report, &user_names), std::vector<std::string>{}) << *report;
  EXPECT_EQ(user_names, 2);
}

// A field of the wrong size or a bad zone name is the caller's mistake: a RunError, and no file left.
TEST(CgnsSolution, DataThatDoNotFitAreRefusedAndNothingIsLeft) {
  const fs::path dir = scratch("misfit");
  ZoneData a = zone_data({4, 3, 2}, 0.0);
  a.p.pop_back();
  const std::vector<CgnsZoneSolution> short_field = {a.view("A")};
  try {
    write_cgns_solution(dir / "f.cgns", short_field, 0.0, 0);
    ADD_FAILURE() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("zone 'A': Pressure has 5 values where 6 are needed"),
              std::string::npos)
        << e.what();
  }
  const ZoneData b = zone_data({3, 3, 3}, 0.0);
  const std::vector<CgnsZoneSolution> twins = {b.view("A"), b.view("A")};
  EXPECT_THROW(write_cgns_solution(dir / "f.cgns", twins, 0.0, 0), RunError);
  const std::vector<CgnsZoneSolution> long_name = {b.view(std::string(33, 'n'))};
  EXPECT_THROW(write_cgns_solution(dir / "f.cgns", long_name, 0.0, 0), RunError);
  EXPECT_TRUE(fs::is_empty(dir));  // neither the file nor its temporary
}

TEST(CgnsSolution, UnwritableFolderIsAWriteErrorNamingTheFile) {
  const fs::path dir = scratch("unwritable");
  const fs::path blocker = dir / "plain-file";
  std::FILE* f = std::fopen(blocker.c_str(), "w");
  std::fclose(f);
  try {
    CgnsSolutionWriter w(blocker / "flow.cgns", 0.0, 0);
    ADD_FAILURE() << "no error";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("plain-file/flow.cgns"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace freeflight::io
