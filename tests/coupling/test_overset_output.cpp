// The VTK of an overset assembly (coupling/overset_output.hpp): one .vts per grid at its pose, with the
// assembly's cell data, the .vtm and the orphans table.

#include <gtest/gtest.h>

#include <cstring>
#include <regex>

#include "coupling/flow_output.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/overset_output.hpp"
#include "flow/gas.hpp"
#include "grid/generators.hpp"
#include "grid/plot3d.hpp"
#include "io/csv_table.hpp"
#include "test_files.hpp"

namespace freeflight::coupling {
namespace {

// The values of the appended raw array `name` of a .vts file (UInt64 byte count, then the data).
template <class T>
std::vector<T> vts_array(const std::string& file, const std::string& name) {
  std::smatch m;
  const std::regex re("Name=\"" + name +
                      "\" NumberOfComponents=\"[0-9]\" format=\"appended\" offset=\"([0-9]+)\"");
  EXPECT_TRUE(std::regex_search(file, m, re)) << name;
  if (m.empty()) return {};
  const std::size_t base = file.find('_', file.find("<AppendedData encoding=\"raw\">")) + 1;
  const std::size_t offset = base + std::stoull(m[1]);
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, file.data() + offset, 8);
  std::vector<T> v(bytes / sizeof(T));
  std::memcpy(v.data(), file.data() + offset + 8, bytes);
  return v;
}

overset::OversetGrid box_grid(const std::string& name, std::array<int, 3> cells) {
  grid::BoxParams p;
  p.cells = cells;
  p.name = name;
  overset::OversetGrid g;
  g.name = name;
  g.block0 = grid::make_box(p);
  return g;
}

TEST(AssemblyVtk, EveryGridWithIblankDonorsOrphansAndFreshCells) {
  const std::vector<overset::OversetGrid> grids = {box_grid("background", {4, 3, 2}),
                                                   box_grid("store", {2, 2, 2})};
  // The store is moved by (10, 0, 0): its points are written where it is.
  const std::vector<RigidTransform> poses = {RigidTransform{},
                                             RigidTransform{Mat3::identity(), Vec3{10, 0, 0}}};
  overset::Assembly a;
  for (const overset::OversetGrid& g : grids)
    a.iblank.emplace_back(g.cells(), grid::block_ghosts, 1, grid::iblank_active);
  a.iblank[0](1, 1, 0) = grid::iblank_hole;
  a.iblank[0](2, 1, 0) = grid::iblank_fringe;
  a.iblank[1](0, 0, 0) = grid::iblank_fringe;
  a.iblank[1](1, 1, 1) = grid::iblank_fringe;
  overset::Receiver r;
  r.grid = 0;
  r.cell = {2, 1, 0};
  r.donor.grid = 1;
  r.non_field_members = 2;
  a.receivers.push_back(r);
  r = {};
  r.grid = 1;
  r.cell = {0, 0, 0};
  r.donor.grid = 0;
  a.receivers.push_back(r);
  r = {};
  r.grid = 1;
  r.cell = {1, 1, 1};
  r.orphan = true;
  r.position = {10.75, 0.75, 0.75};
  a.receivers.push_back(r);
  overset::FreshCell fresh;
  fresh.grid = 0;
  fresh.cell = {3, 2, 1};
  a.fresh.push_back(fresh);

  const std::filesystem::path dir = test::scratch_dir("overset_output_", "vtk");
  std::vector<std::filesystem::path> recorded;
  const std::vector<std::filesystem::path> files = write_assembly_vtk(
      dir, "assembly", grids, poses, a, [&](const std::filesystem::path& f) { recorded.push_back(f); });
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(recorded, files);
  EXPECT_EQ(files[0], dir / "assembly.vtm");
  for (const std::filesystem::path& f : files) EXPECT_TRUE(std::filesystem::is_regular_file(f)) << f;
  const std::string vtm = test::slurp(files[0]);
  EXPECT_NE(vtm.find("assembly/assembly_1.vts"), std::string::npos);
  EXPECT_NE(vtm.find("store"), std::string::npos);

  const std::string bg = test::slurp(files[1]);
  const std::vector<int> ib = vts_array<int>(bg, "iblank");
  ASSERT_EQ(ib.size(), 24u);  // 4 x 3 x 2 cells, i fastest
  EXPECT_EQ(ib[1 + 4 * 1], grid::iblank_hole);
  EXPECT_EQ(ib[2 + 4 * 1], grid::iblank_fringe);
  EXPECT_EQ(ib[0], grid::iblank_active);
  const std::vector<double> donor = vts_array<double>(bg, "donor_grid");
  ASSERT_EQ(donor.size(), 24u);
  EXPECT_EQ(donor[2 + 4 * 1], 1.0);
  EXPECT_EQ(donor[0], -1.0);
  EXPECT_EQ(vts_array<double>(bg, "non_field_members")[2 + 4 * 1], 2.0);
  const std::vector<double> fr = vts_array<double>(bg, "fresh");
  ASSERT_EQ(fr.size(), 24u);
  EXPECT_EQ(fr[3 + 4 * 2 + 12 * 1], 1.0);
  EXPECT_EQ(fr[0], 0.0);

  const std::string st = test::slurp(files[2]);
  const std::vector<double> orphan = vts_array<double>(st, "orphan");
  ASSERT_EQ(orphan.size(), 8u);
  EXPECT_EQ(orphan[1 + 2 + 4], 1.0);
  EXPECT_EQ(orphan[0], 0.0);
  EXPECT_EQ(vts_array<double>(st, "donor_grid")[1 + 2 + 4], -1.0);  // an orphan has no donor
  EXPECT_EQ(vts_array<double>(st, "donor_grid")[0], 0.0);
  const std::vector<double> pts = vts_array<double>(st, "Points");
  ASSERT_EQ(pts.size(), 27u * 3u);
  EXPECT_EQ(pts[0], 10.0);  // vertex (0, 0, 0) of the unit box, moved

  const io::CsvData csv = io::read_csv(files[3]);
  ASSERT_EQ(csv.rows.size(), 1u);
  EXPECT_EQ(csv.rows[0], (std::vector<double>{1, 2, 2, 2, 10.75, 0.75, 0.75}));
}

TEST(AssemblyVtk, RefusesAMismatchedAssembly) {
  const std::vector<overset::OversetGrid> grids = {box_grid("a", {2, 2, 2})};
  const std::vector<RigidTransform> poses(1);
  const overset::Assembly a;  // no iblank
  EXPECT_THROW(write_assembly_vtk(test::scratch_dir("overset_output_", "bad"), "x", grids, poses, a),
               std::invalid_argument);
}

// The flow output's Plot3D grid (cell centres) carries the cells' iblank in an overset case, and no
// iblank array otherwise (the files of a case that never blanks stay as they were).
TEST(FlowPlot3dIblank, CentresCarryTheCellIblankOnlyWhenAsked) {
  FlowConfig cfg;
  FlowBlockConfig b;
  b.box.cells = {3, 2, 2};
  for (flow::Side s : {flow::Side::imin, flow::Side::imax, flow::Side::jmin, flow::Side::jmax,
                       flow::Side::kmin, flow::Side::kmax})
    b.boundaries.push_back({flow::BcKind::farfield, s, IndexBox{{0, 0, 0}, b.box.cells}, -1});
  cfg.blocks = {b};
  FlowBlockSet set = build_flow_blocks(cfg);
  ASSERT_EQ(set.local.size(), 1u);
  set.local[0].grid.iblank()(1, 0, 0) = grid::iblank_hole;
  set.local[0].grid.iblank()(2, 1, 1) = grid::iblank_fringe;
  const std::vector<Vec3> frame(1);
  const Vec3 v_inf = flow::velocity_of(freestream_state(cfg.freestream));
  for (const bool with : {false, true}) {
    const std::filesystem::path dir = test::scratch_dir("overset_output_", with ? "p3d_iblank" : "p3d_plain");
    const std::filesystem::path file = write_flow_plot3d(
        dir, "flow", 1, set, cfg.freestream.gamma, v_inf, frame, 0.0, [](const std::filesystem::path&) {},
        with);
    const grid::Plot3dGrid g = grid::read_plot3d(file);
    ASSERT_EQ(g.blocks.size(), 1u);
    EXPECT_EQ(g.format.iblank, with);
    if (!with) {
      EXPECT_TRUE(g.blocks[0].iblank.empty());
      continue;
    }
    ASSERT_EQ(g.blocks[0].iblank.size(), 12u);  // one per cell centre, i fastest
    EXPECT_EQ(g.blocks[0].iblank[1], grid::iblank_hole);
    EXPECT_EQ(g.blocks[0].iblank[2 + 3 * 1 + 6 * 1], grid::iblank_fringe);
    EXPECT_EQ(g.blocks[0].iblank[0], grid::iblank_active);
  }
}

}  // namespace
}  // namespace freeflight::coupling
