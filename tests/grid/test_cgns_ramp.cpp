// The ramp as 6 CGNS zones (3 along i, 2 along j; one zone with a rotated index orientation, one with a
// flipped one): written with write_cgns_grid, read back with read_cgns_grid, every interface point-matched,
// every face of every zone covered exactly once by an interface or a boundary patch, and the file accepted
// by cgnscheck. The pieces and their interfaces come from index maps into the one-block ramp, so nothing
// here is typed in by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "grid/cgns_grid.hpp"
#include "grid/generators.hpp"
#include "test_cgns_check.hpp"

namespace freeflight::grid {
namespace {

namespace fs = std::filesystem;

// a -> outer(inner(a)).
IndexTransform then_apply(const IndexTransform& outer, const IndexTransform& inner) {
  IndexTransform t;
  for (int d = 0; d < 3; ++d) {
    t.axis[d] = outer.axis[inner.axis[d]];
    t.sign[d] = outer.sign[inner.axis[d]] * inner.sign[d];
  }
  t.offset = outer.vertex(inner.vertex({0, 0, 0}));
  return t;
}

struct Piece {
  StructuredBlock block;
  IndexTransform to_global;  // piece vertex index -> the one-block ramp's vertex index
};

// The piece of `whole` over global cells lo..hi, its own indices oriented by `axis` and `sign` (a proper
// orientation): its direction d runs along global direction axis[d], reversed where sign[d] < 0.
Piece make_piece(const StructuredBlock& whole, int index, std::array<int, 3> lo, std::array<int, 3> hi,
                 std::array<int, 3> axis, std::array<int, 3> sign) {
  Piece p;
  p.to_global.axis = axis;
  p.to_global.sign = sign;
  std::array<int, 3> cells{};
  for (int d = 0; d < 3; ++d) {
    const int g = axis[d];
    cells[d] = hi[g] - lo[g];
    p.to_global.offset[g] = sign[d] > 0 ? lo[g] : hi[g];
  }
  p.block = StructuredBlock("ramp-" + std::to_string(index + 1), index, cells);
  for_each_index(p.block.vertex_box(), [&](int i, int j, int k) {
    const auto g = p.to_global.vertex({i, j, k});
    p.block.set_vertex(i, j, k, whole.vertex(g[0], g[1], g[2]));
  });
  extrapolate_ghost_vertices(p.block);
  return p;
}

// A face's vertex box in the piece's indices and the global box it maps onto.
IndexBox face_vertices(const StructuredBlock& b, Side s) {
  const int d = side_dir(s);
  IndexBox f = b.vertex_box();
  f.lo[d] = side_is_high(s) ? b.cells()[d] : 0;
  f.hi[d] = f.lo[d] + 1;
  return f;
}
IndexBox global_box(const IndexTransform& t, const IndexBox& box) {
  const auto a = t.vertex(box.lo), b = t.vertex({box.hi[0] - 1, box.hi[1] - 1, box.hi[2] - 1});
  IndexBox g;
  for (int d = 0; d < 3; ++d) {
    g.lo[d] = std::min(a[d], b[d]);
    g.hi[d] = std::max(a[d], b[d]) + 1;
  }
  return g;
}
IndexBox boundary_layer(const StructuredBlock& b, Side s) {
  const int d = side_dir(s);
  IndexBox c = b.cell_box();
  c.lo[d] = side_is_high(s) ? b.cells()[d] - 1 : 0;
  c.hi[d] = c.lo[d] + 1;
  return c;
}

struct SixZones {
  std::vector<StructuredBlock> blocks;
  std::vector<BlockInterface> interfaces;
  std::vector<CgnsBoundaryPatch> patches;
};

SixZones six_zone_ramp() {
  RampParams rp;
  rp.cells = {12, 6, 2};
  const StructuredBlock whole = make_ramp(rp);
  const int is[] = {0, 4, 8, 12}, js[] = {0, 3, 6};
  std::vector<Piece> pieces;
  for (int pj = 0; pj < 2; ++pj)
    for (int pi = 0; pi < 3; ++pi) {
      const int n = int(pieces.size());
      std::array<int, 3> axis{0, 1, 2}, sign{1, 1, 1};
      if (n == 1) axis = {1, 0, 2}, sign = {1, -1, 1};  // rotated: i along +j, j along -i
      if (n == 5) sign = {-1, -1, 1};                   // flipped: i and j reversed
      pieces.push_back(make_piece(whole, n, {is[pi], js[pj], 0}, {is[pi + 1], js[pj + 1], 2}, axis, sign));
    }
  // The one-block ramp's conditions, by global side.
  const std::map<Side, std::pair<std::string, std::string>> global_bc = {
      {Side::imin, {"BCInflowSupersonic", ""}},   {Side::imax, {"BCOutflowSupersonic", ""}},
      {Side::jmin, {"BCWallInviscid", "Ramp"}},   {Side::jmax, {"BCFarfield", ""}},
      {Side::kmin, {"BCSymmetryPlane", "Sides"}}, {Side::kmax, {"BCSymmetryPlane", "Sides"}}};
  SixZones z;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const Piece& a = pieces[p];
    for (const auto& [side, unused] : side_names) {
      (void)unused;
      const IndexBox g = global_box(a.to_global, face_vertices(a.block, side));
      bool joined = false;
      for (std::size_t q = 0; q < pieces.size() && !joined; ++q) {
        if (q == p) continue;
        const Piece& b = pieces[q];
        for (const auto& [other, unused2] : side_names) {
          (void)unused2;
          if (global_box(b.to_global, face_vertices(b.block, other)) != g) continue;
          BlockInterface f;
          f.block = int(p);
          f.side = side;
          f.cells = boundary_layer(a.block, side);
          f.donor = int(q);
          f.to_donor = then_apply(b.to_global.inverse(), a.to_global);
          z.interfaces.push_back(f);
          joined = true;
          break;
        }
      }
      if (joined) continue;
      const int d = side_dir(side);
      const Side gs = side_of(a.to_global.axis[d], side_is_high(side) == (a.to_global.sign[d] > 0));
      const auto& [type, family] = global_bc.at(gs);
      z.patches.push_back(
          {int(p), side, boundary_layer(a.block, side), std::string(name_of(gs)), type, family});
    }
    z.blocks.push_back(a.block);
  }
  return z;
}

TEST(CgnsRamp, SixZonesWithRotatedAndFlippedOrientationsReadBack) {
  const SixZones z = six_zone_ramp();
  ASSERT_EQ(z.interfaces.size(), 14u);  // 4 faces across i, 3 across j, each from both sides
  // ramp-2 (rotated: i along the ramp's +j, j along its -i) meets ramp-1 with its jmax face.
  const auto r21 = std::find_if(z.interfaces.begin(), z.interfaces.end(),
                                [](const BlockInterface& f) { return f.block == 1 && f.donor == 0; });
  ASSERT_NE(r21, z.interfaces.end());
  EXPECT_EQ(r21->side, Side::jmax);
  EXPECT_EQ((std::array{r21->to_donor.cgns_code(0), r21->to_donor.cgns_code(1), r21->to_donor.cgns_code(2)}),
            (std::array{2, -1, 3}));
  const fs::path dir = fs::temp_directory_path() / "ff_test_cgns_ramp";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "ramp6.cgns";
  write_cgns_grid(file, z.blocks, z.interfaces, z.patches);
  const CgnsGrid g = read_cgns_grid(file);  // checks every interface's vertices coincide

  ASSERT_EQ(g.blocks.size(), 6u);
  for (std::size_t b = 0; b < 6; ++b) {
    EXPECT_EQ(g.blocks[b].name(), z.blocks[b].name());
    for_each_index(z.blocks[b].vertex_box(), [&](int i, int j, int k) {
      ASSERT_EQ(g.blocks[b].vertex(i, j, k), z.blocks[b].vertex(i, j, k));
    });
  }
  ASSERT_EQ(g.interfaces.size(), z.interfaces.size());
  for (std::size_t n = 0; n < g.interfaces.size(); ++n) {
    EXPECT_EQ(g.interfaces[n].block, z.interfaces[n].block);
    EXPECT_EQ(g.interfaces[n].side, z.interfaces[n].side);
    EXPECT_EQ(g.interfaces[n].cells, z.interfaces[n].cells);
    EXPECT_EQ(g.interfaces[n].donor, z.interfaces[n].donor);
    EXPECT_EQ(g.interfaces[n].to_donor, z.interfaces[n].to_donor);
  }
  // Every face of every zone is covered exactly once, by an interface or a patch.
  std::map<std::pair<int, Side>, int> cover;
  for (const BlockInterface& f : g.interfaces) ++cover[{f.block, f.side}];
  for (const CgnsBoundaryPatch& p : g.patches) ++cover[{p.zone, p.side}];
  EXPECT_EQ(cover.size(), 36u);
  for (const auto& [face, n] : cover) EXPECT_EQ(n, 1) << "zone " << face.first << " " << name_of(face.second);
  // The wall is the ramp's jmin wherever a zone's own face lies on it: on ramp-2 (rotated) that is imin.
  int walls = 0;
  for (const CgnsBoundaryPatch& p : g.patches)
    if (p.bc_type == "BCWallInviscid") {
      ++walls;
      EXPECT_EQ(p.family, "Ramp");
      EXPECT_LT(p.zone, 3);
      EXPECT_EQ(p.side, p.zone == 1 ? Side::imin : Side::jmin);
    }
  EXPECT_EQ(walls, 3);

  if (!test::have_cgnscheck())
    GTEST_SKIP() << "cgnscheck not found (Debian cgns-convert; scripts/install-deps)";
  const auto report = test::cgnscheck_report(file);
  ASSERT_TRUE(report);
  EXPECT_EQ(test::cgnscheck_findings(*report), std::vector<std::string>{}) << *report;
}

}  // namespace
}  // namespace freeflight::grid
