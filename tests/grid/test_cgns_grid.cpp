// CGNS grids: what write_cgns_grid writes, read_cgns_grid reads back (coordinates, Zone1to1 interfaces
// with rotated and flipped index orientations, boundary patches with and without families), the
// library's own checker accepts, and every interface read maps each receiver face vertex onto the
// coincident donor vertex.
#include <cgns_io.h>
#include <cgnslib.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "core/error.hpp"
#include "grid/cgns_grid.hpp"
#include "test_cgns_check.hpp"

// The CGNS library (Debian's 3.4) leaks its own small allocations (cgi_malloc) when cg_open refuses a
// file, here the files with a bad Transform that the library itself rejects: not ours to free, so the
// leak checker of the sanitizer build is told to ignore allocations made inside libcgns.
extern "C" const char* __lsan_default_suppressions() { return "leak:libcgns.so\n"; }

namespace freeflight::grid {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ff_test_cgns_grid_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A point of the global (G) lattice, gently curved so that a swapped or reversed index shows.
Vec3 shape(double x, double y, double z) { return {x + 0.05 * std::sin(y), y + 0.05 * std::sin(x), z}; }

StructuredBlock make_block(const std::string& name, int index, std::array<int, 3> cells,
                           const std::function<std::array<int, 3>(int, int, int)>& lattice) {
  StructuredBlock b(name, index, cells, "test");
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    const auto g = lattice(i, j, k);
    b.set_vertex(i, j, k, shape(g[0], g[1], 0.5 * g[2]));
  });
  extrapolate_ghost_vertices(b);
  return b;
}

// Three zones of one lattice: A on x 0..4, y 0..3; B beside it on x 4..7 with its i along +y and j along
// -x (a rotated orientation, Transform (-2, 1, 3) from A); C above A on y 3..5 with i and j reversed (a
// flipped one, Transform (-1, -2, 3)). All right-handed, k along z.
struct ThreeZones {
  std::vector<StructuredBlock> blocks;
  std::vector<BlockInterface> interfaces;  // both sides of both interfaces
  std::vector<CgnsBoundaryPatch> patches;
};

ThreeZones three_zones() {
  ThreeZones t;
  t.blocks.push_back(make_block("A", 0, {4, 3, 2}, [](int i, int j, int k) { return std::array{i, j, k}; }));
  t.blocks.push_back(make_block("B", 1, {3, 3, 2}, [](int i, int j, int k) {
    return std::array{7 - j, i, k};
  }));
  t.blocks.push_back(make_block("C", 2, {4, 2, 2}, [](int i, int j, int k) {
    return std::array{4 - i, 5 - j, k};
  }));
  BlockInterface ab;  // A's imax face is B's jmax face: B (i, j, k) = (jA, 7 - iA, kA)
  ab.block = 0;
  ab.side = Side::imax;
  ab.cells = {{3, 0, 0}, {4, 3, 2}};
  ab.donor = 1;
  ab.to_donor = {{1, 0, 2}, {-1, 1, 1}, {0, 7, 0}};
  BlockInterface ac;  // A's jmax face is C's jmax face: C (i, j, k) = (4 - iA, 5 - jA, kA)
  ac.block = 0;
  ac.side = Side::jmax;
  ac.cells = {{0, 2, 0}, {4, 3, 2}};
  ac.donor = 2;
  ac.to_donor = {{0, 1, 2}, {-1, -1, 1}, {4, 5, 0}};
  t.interfaces = {ab, reversed(ab), ac, reversed(ac)};
  t.patches = {
      {0, Side::imin, {{0, 0, 0}, {1, 3, 2}}, "inflow", "BCFarfield", ""},
      {0, Side::jmin, {{0, 0, 0}, {4, 1, 2}}, "ramp", "BCWallInviscid", "Ramp"},
      {1, Side::kmax, {{0, 0, 1}, {2, 3, 2}}, "side-a", "BCSymmetryPlane", ""},  // a partial face
      {1, Side::kmax, {{2, 0, 1}, {3, 3, 2}}, "side-b", "BCSymmetryPlane", "Sides"},
  };
  return t;
}

bool same_interface(const BlockInterface& a, const BlockInterface& b) {
  return a.block == b.block && a.side == b.side && a.cells == b.cells && a.donor == b.donor &&
         a.to_donor == b.to_donor;
}

// Every vertex of the receiver's face patch lies on the donor vertex to_donor names.
void expect_coincident(const CgnsGrid& g, const BlockInterface& f) {
  const int d = side_dir(f.side);
  IndexBox face{f.cells.lo, {f.cells.hi[0] + 1, f.cells.hi[1] + 1, f.cells.hi[2] + 1}};
  face.lo[d] = side_is_high(f.side) ? f.cells.hi[d] : 0;
  face.hi[d] = face.lo[d] + 1;
  const StructuredBlock& r = g.blocks.at(std::size_t(f.block));
  const StructuredBlock& o = g.blocks.at(std::size_t(f.donor));
  int checked = 0;
  for_each_index(face, [&](int i, int j, int k) {
    const auto b = f.to_donor.vertex({i, j, k});
    ASSERT_TRUE(o.vertex_box().contains(b[0], b[1], b[2])) << f.origin;
    EXPECT_EQ(norm(r.vertex(i, j, k) - o.vertex(b[0], b[1], b[2])), 0.0)
        << f.origin << " at " << i << "," << j << "," << k;
    ++checked;
  });
  EXPECT_GT(checked, 0);
}

TEST(CgnsGrid, WrittenZonesInterfacesAndPatchesReadBack) {
  const ThreeZones t = three_zones();
  const fs::path file = scratch("roundtrip") / "three.cgns";
  write_cgns_grid(file, t.blocks, t.interfaces, t.patches);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  const CgnsGrid g = read_cgns_grid(file);

  ASSERT_EQ(g.blocks.size(), 3u);
  for (std::size_t b = 0; b < 3; ++b) {
    EXPECT_EQ(g.blocks[b].name(), t.blocks[b].name());
    EXPECT_EQ(g.blocks[b].index(), int(b));
    EXPECT_EQ(g.blocks[b].source(), file.string());
    EXPECT_EQ(g.blocks[b].cells(), t.blocks[b].cells());
    for_each_index(t.blocks[b].vertex_box(), [&](int i, int j, int k) {
      EXPECT_EQ(g.blocks[b].vertex(i, j, k), t.blocks[b].vertex(i, j, k));  // doubles, exactly
    });
    // Ghost vertices are extrapolated, as for a Plot3D grid.
    EXPECT_DOUBLE_EQ(g.blocks[b].vertex(-1, 0, 0).x,
                     2 * t.blocks[b].vertex(0, 0, 0).x - t.blocks[b].vertex(1, 0, 0).x);
  }

  ASSERT_EQ(g.interfaces.size(), t.interfaces.size());  // both sides in the file: none added
  for (const BlockInterface& w : t.interfaces)
    EXPECT_EQ(std::count_if(g.interfaces.begin(), g.interfaces.end(),
                            [&](const BlockInterface& r) { return same_interface(r, w); }),
              1);
  for (const BlockInterface& f : g.interfaces) expect_coincident(g, f);
  EXPECT_EQ(g.interfaces[0].origin, file.string() + ":A/Interface1");
  EXPECT_EQ(g.interfaces[0].to_donor.cgns_code(0), -2);  // the rotated one, as CGNS writes it
  EXPECT_EQ(g.interfaces[0].to_donor.cgns_code(1), 1);

  ASSERT_EQ(g.patches.size(), t.patches.size());
  for (std::size_t p = 0; p < t.patches.size(); ++p) {
    EXPECT_EQ(g.patches[p].zone, t.patches[p].zone);
    EXPECT_EQ(g.patches[p].side, t.patches[p].side);
    EXPECT_EQ(g.patches[p].cells, t.patches[p].cells);
    EXPECT_EQ(g.patches[p].name, t.patches[p].name);
    EXPECT_EQ(g.patches[p].bc_type, t.patches[p].bc_type);  // a family's condition: the family's BCType
    EXPECT_EQ(g.patches[p].family, t.patches[p].family);
  }
}

TEST(CgnsGrid, CgnscheckAcceptsTheWrittenGrid) {
  if (!test::have_cgnscheck())
    GTEST_SKIP() << "cgnscheck not found (Debian cgns-convert; scripts/install-deps)";
  const ThreeZones t = three_zones();
  const fs::path file = scratch("cgnscheck") / "three.cgns";
  write_cgns_grid(file, t.blocks, t.interfaces, t.patches);
  const auto report = test::cgnscheck_report(file);
  ASSERT_TRUE(report);
  int user_names = 0;
  EXPECT_EQ(test::cgnscheck_findings(*report, &user_names), std::vector<std::string>{}) << *report;
  EXPECT_EQ(user_names, 0);
}

// ---- files written with the CGNS library directly, as another program would --------------------

// A file of one base with structured zones of the given vertex counts on a unit lattice, left open.
class RawFile {
 public:
  RawFile(const fs::path& file, int cell_dim = 3) {
    EXPECT_EQ(cg_open(file.c_str(), CG_MODE_WRITE, &fn), CG_OK) << cg_get_error();
    EXPECT_EQ(cg_base_write(fn, "Base", cell_dim, 3, &base), CG_OK) << cg_get_error();
  }
  ~RawFile() { close(); }
  void close() {
    if (fn >= 0) cg_close(fn);
    fn = -1;
  }
  int zone(const char* name, std::array<int, 3> nv, double x0 = 0.0, bool single = false) {
    cgsize_t size[9] = {nv[0], nv[1], nv[2], nv[0] - 1, nv[1] - 1, nv[2] - 1, 0, 0, 0};
    int z = 0;
    EXPECT_EQ(cg_zone_write(fn, base, name, size, CGNS_ENUMV(Structured), &z), CG_OK) << cg_get_error();
    std::vector<double> x, y, zz;
    for (int k = 0; k < nv[2]; ++k)
      for (int j = 0; j < nv[1]; ++j)
        for (int i = 0; i < nv[0]; ++i) {
          x.push_back(x0 + i + 0.1);
          y.push_back(j + 0.1);
          zz.push_back(k + 0.1);
        }
    const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    std::vector<double>* v[3] = {&x, &y, &zz};
    for (int c = 0; c < 3; ++c) {
      int index = 0;
      if (single) {
        std::vector<float> f(v[c]->begin(), v[c]->end());
        EXPECT_EQ(cg_coord_write(fn, base, z, CGNS_ENUMV(RealSingle), names[c], f.data(), &index), CG_OK);
      } else {
        EXPECT_EQ(cg_coord_write(fn, base, z, CGNS_ENUMV(RealDouble), names[c], v[c]->data(), &index), CG_OK);
      }
    }
    return z;
  }
  void one_to_one(int zone, const char* name, const char* donor, std::array<cgsize_t, 6> range,
                  std::array<cgsize_t, 6> drange, std::array<int, 3> transform) {
    int index = 0;
    EXPECT_EQ(
        cg_1to1_write(fn, base, zone, name, donor, range.data(), drange.data(), transform.data(), &index),
        CG_OK)
        << cg_get_error();
  }
  int fn = -1;
  int base = 0;
};

// Overwrites the data of node `path` (e.g. "/Base/L/ZoneGridConnectivity/LR/Transform") of a closed file,
// below the mid-level library, which refuses to write some of the broken values read here.
template <class T>
void overwrite_node(const fs::path& file, const std::string& path, const std::vector<T>& data) {
  int fn = 0, cgio = 0;
  double root = 0.0, node = 0.0;
  ASSERT_EQ(cg_open(file.c_str(), CG_MODE_MODIFY, &fn), CG_OK) << cg_get_error();
  ASSERT_EQ(cg_get_cgio(fn, &cgio), CG_OK);
  ASSERT_EQ(cg_root_id(fn, &root), CG_OK);
  ASSERT_EQ(cgio_get_node_id(cgio, root, path.c_str(), &node), CGIO_ERR_NONE) << path;
  ASSERT_EQ(cgio_write_all_data(cgio, node, data.data()), CGIO_ERR_NONE) << path;
  ASSERT_EQ(cg_close(fn), CG_OK);
}

std::string read_error(const fs::path& file) {
  try {
    read_cgns_grid(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// Two 3 x 3 x 3-vertex zones side by side along x: L's imax face is R's imin face.
fs::path two_zone_file(const fs::path& dir, std::array<int, 3> transform, std::array<cgsize_t, 6> drange,
                       bool both_sides = true, double r_x0 = 2.0) {
  const fs::path file = dir / "two.cgns";
  RawFile f(file);
  const int l = f.zone("L", {3, 3, 3});
  const int r = f.zone("R", {3, 3, 3}, r_x0);
  f.one_to_one(l, "LR", "R", {3, 1, 1, 3, 3, 3}, drange, transform);
  if (both_sides) f.one_to_one(r, "RL", "L", {1, 1, 1, 1, 3, 3}, {3, 1, 1, 3, 3, 3}, {1, 2, 3});
  return file;
}

TEST(CgnsGrid, OneSidedInterfaceGetsItsOtherSide) {
  const fs::path file = two_zone_file(scratch("one_sided"), {1, 2, 3}, {1, 1, 1, 1, 3, 3}, false);
  const CgnsGrid g = read_cgns_grid(file);
  ASSERT_EQ(g.interfaces.size(), 2u);
  EXPECT_EQ(g.interfaces[0].block, 0);
  EXPECT_EQ(g.interfaces[0].side, Side::imax);
  EXPECT_EQ(g.interfaces[0].cells, (IndexBox{{1, 0, 0}, {2, 2, 2}}));
  EXPECT_EQ(g.interfaces[0].to_donor.offset, (std::array<int, 3>{-2, 0, 0}));
  EXPECT_EQ(g.interfaces[1].block, 1);
  EXPECT_EQ(g.interfaces[1].side, Side::imin);
  EXPECT_EQ(g.interfaces[1].cells, (IndexBox{{0, 0, 0}, {1, 2, 2}}));
  for (const BlockInterface& f : g.interfaces) expect_coincident(g, f);
}

// A case that uses zones C and A (as its blocks 0 and 1) keeps only the A-C interface, renumbered.
TEST(CgnsGrid, InterfacesForTheBlocksOfACase) {
  const ThreeZones t = three_zones();
  CgnsGrid g;
  g.blocks = t.blocks;
  g.interfaces = t.interfaces;
  const std::vector<int> block_of_zone = {1, -1, 0};
  const std::vector<BlockInterface> f = interfaces_for_blocks(g, block_of_zone);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].block, 1);  // A's jmax face
  EXPECT_EQ(f[0].side, Side::jmax);
  EXPECT_EQ(f[0].donor, 0);
  EXPECT_EQ(f[0].to_donor, t.interfaces[2].to_donor);
  EXPECT_EQ(f[1].block, 0);
  EXPECT_EQ(f[1].donor, 1);
}

// A periodic pair of a block with itself (imin joined to imax, 0.3 apart in x): SIDS's Translation carries
// the receiving face onto the donor's, freeflight's translation is the receiver minus the donor, and it
// comes back in double precision though the library stores it in single (0.3f is not 0.3).
TEST(CgnsGrid, PeriodicPairKeepsItsTranslation) {
  StructuredBlock b = make_block("P", 0, {2, 3, 2}, [](int i, int j, int k) { return std::array{i, j, k}; });
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {  // straight in x, so the faces are translates
    b.set_vertex(i, j, k, Vec3{0.15 * i, j + 0.1 * k, 0.5 * k});
  });
  BlockInterface low;  // imin receives from imax: receiver vertex (0, j, k) is donor vertex (2, j, k)
  low.block = low.donor = 0;
  low.side = Side::imin;
  low.cells = {{0, 0, 0}, {1, 3, 2}};
  low.to_donor.offset = {2, 0, 0};
  low.translation = {-0.3, 0.0, 0.0};
  const std::vector<BlockInterface> written = {low, reversed(low)};
  const fs::path file = scratch("periodic") / "periodic.cgns";
  write_cgns_grid(file, std::span(&b, 1), written, {});
  const CgnsGrid g = read_cgns_grid(file);
  ASSERT_EQ(g.interfaces.size(), 2u);
  for (std::size_t n = 0; n < 2; ++n) {
    EXPECT_TRUE(same_interface(g.interfaces[n], written[n]));
    EXPECT_EQ(g.interfaces[n].translation, written[n].translation);
  }
  int fn = 0;
  ASSERT_EQ(cg_open(file.c_str(), CG_MODE_READ, &fn), CG_OK);
  float center[3], angle[3], translation[3];
  ASSERT_EQ(cg_1to1_periodic_read(fn, 1, 1, 1, center, angle, translation), CG_OK) << cg_get_error();
  EXPECT_EQ(translation[0], 0.3f);  // from the imin face (x = 0) onto the imax face (x = 0.3)
  cg_close(fn);
  if (test::have_cgnscheck()) {
    const auto report = test::cgnscheck_report(file);
    ASSERT_TRUE(report);
    EXPECT_EQ(test::cgnscheck_findings(*report), std::vector<std::string>{}) << *report;
  }
}

TEST(CgnsGrid, SinglePrecisionCoordinatesAreRead) {
  const fs::path file = scratch("single") / "single.cgns";
  {
    RawFile f(file);
    f.zone("S", {2, 3, 2}, 0.0, true);
  }
  const CgnsGrid g = read_cgns_grid(file);
  ASSERT_EQ(g.blocks.size(), 1u);
  EXPECT_EQ(g.blocks[0].vertex(1, 2, 1), (Vec3{double(1.1f), double(2.1f), double(1.1f)}));
  EXPECT_TRUE(g.interfaces.empty());
  EXPECT_TRUE(g.patches.empty());
}

TEST(CgnsGrid, FaceCentreBoundaryRangesNameCells) {
  const fs::path file = scratch("face_centre") / "fc.cgns";
  {
    RawFile f(file);
    const int z = f.zone("F", {4, 3, 2});
    cgsize_t wall[6] = {1, 1, 1, 3, 1, 1};  // JFaceCenter on j = 1: cells i 1..3, k 1
    int bc = 0;
    EXPECT_EQ(
        cg_boco_write(f.fn, f.base, z, "wall", CGNS_ENUMV(BCWall), CGNS_ENUMV(PointRange), 2, wall, &bc),
        CG_OK);
    EXPECT_EQ(cg_boco_gridlocation_write(f.fn, f.base, z, bc, CGNS_ENUMV(JFaceCenter)), CG_OK)
        << cg_get_error();
  }
  const CgnsGrid g = read_cgns_grid(file);
  ASSERT_EQ(g.patches.size(), 1u);
  EXPECT_EQ(g.patches[0].side, Side::jmin);
  EXPECT_EQ(g.patches[0].cells, (IndexBox{{0, 0, 0}, {3, 1, 1}}));
  EXPECT_EQ(g.patches[0].bc_type, "BCWall");
  EXPECT_EQ(g.patches[0].family, "");
}

// ---- hostile files: an InputError naming the file, the zone and the node ------------------------

TEST(CgnsGridHostile, MissingFileAndDirectoryAndNonCgnsFile) {
  const fs::path dir = scratch("hostile_files");
  EXPECT_NE(read_error(dir / "none.cgns").find("none.cgns: cannot be opened: no such file"),
            std::string::npos)
      << read_error(dir / "none.cgns");
  EXPECT_NE(read_error(dir).find("is a directory"), std::string::npos);
  const fs::path text = dir / "text.cgns";
  std::FILE* f = std::fopen(text.c_str(), "w");
  std::fputs("this is not a CGNS file\n", f);
  std::fclose(f);
  const std::string e = read_error(text);
  EXPECT_NE(e.find("text.cgns: cannot be opened as a CGNS file"), std::string::npos) << e;
}

TEST(CgnsGridHostile, UnstructuredZoneIsRefused) {
  const fs::path file = scratch("unstructured") / "u.cgns";
  {
    RawFile f(file);
    cgsize_t size[3] = {8, 1, 0};
    int z = 0;
    EXPECT_EQ(cg_zone_write(f.fn, f.base, "tets", size, CGNS_ENUMV(Unstructured), &z), CG_OK)
        << cg_get_error();
  }
  const std::string e = read_error(file);
  EXPECT_NE(
      e.find("u.cgns: zone 1 'tets', ZoneType: is Unstructured: freeflight reads structured zones only"),
      std::string::npos)
      << e;
}

TEST(CgnsGridHostile, TwoDimensionalBaseIsRefused) {
  const fs::path file = scratch("two_d") / "flat.cgns";
  { RawFile f(file, 2); }
  const std::string e = read_error(file);
  EXPECT_NE(e.find("flat.cgns: base 'Base' has cell dimension 2"), std::string::npos) << e;
}

TEST(CgnsGridHostile, BadTransformsAreRefused) {
  struct Case {
    std::vector<int> transform;
    std::vector<cgsize_t> drange;
    const char* expected;
  };
  // (1, 2, 4): the library itself refuses to open the file; the reader passes its reason on.
  // Written as a good interface, then broken below the library (it checks some of this on writing).
  const Case cases[] = {
      {{1, 1, 3}, {1, 1, 1, 1, 3, 3}, "Transform (1, 1, 3) is not a permutation of 1, 2, 3"},
      {{1, 2, 4}, {1, 1, 1, 1, 3, 3}, "cannot be opened as a CGNS file: Invalid transformation matrix"},
      {{-1, 2, 3}, {1, 1, 1, 1, 3, 3}, "is a mirror (determinant -1)"},
      {{1, 2, 3},
       {1, 1, 1, 1, 3, 2},
       "maps PointRange (3, 1, 1)-(3, 3, 3) onto (1, 1, 1)-(1, 3, 3), not PointRangeDonor (1, 1, 1)-(1, 3, "
       "2)"},
      {{-1, -2, 3},
       {1, 3, 1, 1, 1, 3},
       "pairs this zone's imax face with the donor's imax face, but PointRangeDonor lies on its imin face"},
  };
  int n = 0;
  for (const Case& c : cases) {
    const fs::path file =
        two_zone_file(scratch("transform" + std::to_string(n++)), {1, 2, 3}, {1, 1, 1, 1, 3, 3});
    overwrite_node(file, "/Base/L/ZoneGridConnectivity/LR/PointRangeDonor", c.drange);
    overwrite_node(file, "/Base/L/ZoneGridConnectivity/LR/Transform", c.transform);
    const std::string e = read_error(file);
    EXPECT_NE(e.find("two.cgns: "), std::string::npos) << e;
    if (c.transform[2] != 4) {
      EXPECT_NE(e.find("two.cgns: zone 1 'L', ZoneGridConnectivity/LR: "), std::string::npos) << e;
    }
    EXPECT_NE(e.find(c.expected), std::string::npos) << e;
  }
}

TEST(CgnsGridHostile, RangesThatAreNoFaceAndUnknownDonorsAreRefused) {
  const fs::path dir = scratch("ranges");
  {
    RawFile f(dir / "edge.cgns");
    const int l = f.zone("L", {3, 3, 3});
    f.zone("R", {3, 3, 3}, 2.0);
    f.one_to_one(l, "LR", "R", {3, 1, 1, 3, 3, 1}, {1, 1, 1, 1, 3, 1}, {1, 2, 3});  // an edge
  }
  std::string e = read_error(dir / "edge.cgns");
  EXPECT_NE(e.find("zone 1 'L', ZoneGridConnectivity/LR: PointRange (3, 1, 1)-(3, 3, 1) is not a face patch"),
            std::string::npos)
      << e;
  {
    RawFile f(dir / "inside.cgns");
    const int l = f.zone("L", {3, 3, 3});
    f.zone("R", {3, 3, 3}, 2.0);
    f.one_to_one(l, "LR", "R", {2, 1, 1, 2, 3, 3}, {1, 1, 1, 1, 3, 3}, {1, 2, 3});  // an interior plane
  }
  e = read_error(dir / "inside.cgns");
  EXPECT_NE(e.find("PointRange (2, 1, 1)-(2, 3, 3) is not a face patch"), std::string::npos) << e;
  {
    RawFile f(dir / "donor.cgns");
    const int l = f.zone("L", {3, 3, 3});
    f.one_to_one(l, "LX", "X", {3, 1, 1, 3, 3, 3}, {1, 1, 1, 1, 3, 3}, {1, 2, 3});
  }
  e = read_error(dir / "donor.cgns");
  EXPECT_NE(e.find("zone 1 'L', ZoneGridConnectivity/LX: names donor zone 'X', which base 1 lacks"),
            std::string::npos)
      << e;
}

TEST(CgnsGridHostile, FacesThatDoNotMeetAreRefused) {
  // R starts at x = 2.5: a well-formed interface whose vertices lie half a cell apart.
  const fs::path file = two_zone_file(scratch("apart"), {1, 2, 3}, {1, 1, 1, 1, 3, 3}, true, 2.5);
  const std::string e = read_error(file);
  EXPECT_NE(
      e.find("two.cgns: zone 1 'L', ZoneGridConnectivity/LR: vertex (3, 1, 1) lies 0.5 from its donor vertex "
             "under Transform (1, 2, 3), over 1e-6 of the patch's smallest edge (1)"),
      std::string::npos)
      << e;
}

TEST(CgnsGridHostile, GeneralConnectivityAndMissingCoordinatesAreRefused) {
  const fs::path dir = scratch("general");
  {
    RawFile f(dir / "abutting.cgns");
    const int l = f.zone("L", {3, 3, 3});
    f.zone("R", {3, 3, 3}, 2.0);
    // One vertex of L abutting one of R, by point lists (the form Zone1to1 replaces).
    const cgsize_t pts[3] = {3, 1, 1}, donor[3] = {1, 1, 1};
    int index = 0;
    EXPECT_EQ(cg_conn_write(f.fn, f.base, l, "LR", CGNS_ENUMV(Vertex), CGNS_ENUMV(Abutting),
                            CGNS_ENUMV(PointList), 1, pts, "R", CGNS_ENUMV(Structured),
                            CGNS_ENUMV(PointListDonor), CGNS_ENUMV(Integer), 1, donor, &index),
              CG_OK)
        << cg_get_error();
  }
  std::string e = read_error(dir / "abutting.cgns");
  EXPECT_NE(
      e.find("abutting.cgns: zone 1 'L', ZoneGridConnectivity: holds a general GridConnectivity_t node"),
      std::string::npos)
      << e;
  {
    RawFile f(dir / "polar.cgns");
    cgsize_t size[9] = {3, 3, 3, 2, 2, 2, 0, 0, 0};
    int z = 0, c = 0;
    EXPECT_EQ(cg_zone_write(f.fn, f.base, "Q", size, CGNS_ENUMV(Structured), &z), CG_OK);
    std::vector<double> v(27, 1.0);
    EXPECT_EQ(cg_coord_write(f.fn, f.base, z, CGNS_ENUMV(RealDouble), "CoordinateR", v.data(), &c), CG_OK);
  }
  e = read_error(dir / "polar.cgns");
  EXPECT_NE(e.find("polar.cgns: zone 1 'Q', GridCoordinates/CoordinateX: cannot be read"), std::string::npos)
      << e;
  EXPECT_NE(e.find("freeflight needs Cartesian CoordinateX, CoordinateY, CoordinateZ"), std::string::npos)
      << e;
}

TEST(CgnsGrid, AdfFilesAreReadToo) {
  const fs::path file = scratch("adf") / "old.cgns";
  ASSERT_EQ(cg_set_file_type(CG_FILE_ADF), CG_OK);
  {
    RawFile f(file);
    f.zone("A", {3, 2, 2});
  }
  cg_set_file_type(CG_FILE_NONE);  // back to the library's default (HDF5)
  int type = 0;
  ASSERT_EQ(cg_is_cgns(file.c_str(), &type), CG_OK);
  EXPECT_EQ(type, CG_FILE_ADF);
  const CgnsGrid g = read_cgns_grid(file);
  ASSERT_EQ(g.blocks.size(), 1u);
  EXPECT_EQ(g.blocks[0].vertex(2, 1, 1), (Vec3{2.1, 1.1, 1.1}));
}

TEST(CgnsGridHostile, PointListBoundaryIsRefused) {
  const fs::path file = scratch("point_list") / "pl.cgns";
  {
    RawFile f(file);
    const int z = f.zone("P", {3, 3, 3});
    cgsize_t pts[6] = {1, 1, 1, 1, 2, 1};
    int bc = 0;
    EXPECT_EQ(cg_boco_write(f.fn, f.base, z, "wall", CGNS_ENUMV(BCWall), CGNS_ENUMV(PointList), 2, pts, &bc),
              CG_OK)
        << cg_get_error();
  }
  const std::string e = read_error(file);
  EXPECT_NE(e.find("pl.cgns: zone 1 'P', ZoneBC/wall: is given by PointList with 2 points"),
            std::string::npos)
      << e;
}

TEST(CgnsGridHostile, LeftHandedZoneIsRefusedByTheGeometryCheck) {
  const fs::path file = scratch("left") / "left.cgns";
  {
    RawFile f(file);
    const int z = f.zone("M", {3, 3, 3});
    // Mirror the zone in x: the same lattice, now left-handed.
    std::vector<double> x;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) x.push_back(-(i + 0.1));
    int index = 0;
    EXPECT_EQ(cg_coord_write(f.fn, f.base, z, CGNS_ENUMV(RealDouble), "CoordinateX", x.data(), &index),
              CG_OK);
  }
  EXPECT_THROW(read_cgns_grid(file), InputError);
}

}  // namespace
}  // namespace freeflight::grid
