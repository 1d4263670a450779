// The ramp as one block and as six (issue 13, verification): the same Mach 2 flow over a 15 degree ramp on
// one 48 x 16 x 2 block, on six blocks cut from it in i and in j (one with a rotated, one with a flipped
// index orientation, joined by the automatic interface search), and on the one block split into pieces by
// [partition] max_piece_cells; the six blocks also as a CGNS file with its Zone1to1 interfaces and BC
// patches. Converged, all four hold the same field to 1e-10, and the cut grids
// need at most 10 % more steps to the same residual drop (the implicit update exchanges dQ at the
// interfaces between sweeps).
//
// Why 1e-10: every face flux is computed from the same four states and the same face vertices in every
// layout, so the discrete equations are the same; only round-off differs (a rotated block computes its
// face areas and sums its faces in another order), and a residual converged 12 orders below its start
// leaves the fields within ~1e-12 of the discrete solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

#include "coupling/cgns_boundary_kinds.hpp"
#include "coupling/flow_run.hpp"
#include "grid/cgns_grid.hpp"
#include "grid/derived_block.hpp"
#include "grid/generators.hpp"
#include "grid/interface_detection.hpp"
#include "grid/metrics.hpp"
#include "grid/plot3d.hpp"

namespace freeflight {
namespace {

namespace fs = std::filesystem;
using coupling::BlockSource;
using coupling::FlowBlockConfig;
using coupling::FlowConfig;
using flow::BcKind;
using grid::Side;

grid::RampParams ramp_params() {
  grid::RampParams p;
  p.cells = {48, 16, 2};
  p.upstream_length = 0.5;
  p.ramp_length = 1.5;
  p.height = 1.0;
  p.span = 0.1;
  return p;
}

// The ramp's condition on each of its six faces.
BcKind ramp_kind(Side s) {
  switch (s) {
    case Side::imin:
      return BcKind::supersonic_inflow;
    case Side::imax:
    case Side::jmax:
      return BcKind::extrapolation;
    case Side::jmin:
      return BcKind::tangent_wall;
    case Side::kmin:
    case Side::kmax:
      return BcKind::symmetry;
  }
  return BcKind::farfield;
}

FlowConfig base_case() {
  FlowConfig cfg;
  cfg.title = "ramp";
  cfg.freestream.mach = 2.0;
  cfg.time.integrator = flow::Integrator::steady;
  cfg.time.steps = 600;
  cfg.time.residual_orders = 12.0;
  // minmod: van Albada's smooth limiter chatters at the shock of so coarse a grid and stalls near 1e-2.
  cfg.numerics.limiter = flow::Limiter::minmod;
  cfg.time.controls.cfl = 20.0;
  cfg.time.controls.inner = 6;
  cfg.time.cfl_control.enabled = false;
  cfg.output.vtk = false;
  cfg.output.plot3d = false;
  cfg.output.checkpoint_minutes = 0.0;
  return cfg;
}

FlowConfig one_block() {
  FlowConfig cfg = base_case();
  FlowBlockConfig b;
  b.source = BlockSource::ramp;
  b.ramp = ramp_params();
  const IndexBox all{{0, 0, 0}, b.ramp.cells};
  for (int s = 0; s < 6; ++s) b.boundaries.push_back({ramp_kind(Side(s)), Side(s), all});
  cfg.blocks = {b};
  return cfg;
}

// Six blocks cut at i = 16, 32 and j = 8, block 2 rotated a quarter turn about k, block 4 turned half a
// turn (i and j both reversed), written to one Plot3D file; each face on the ramp's boundary keeps the
// ramp's condition (renamed to the face it became), the cut faces are left to the automatic search.
// The SIDS BCType of the ramp's conditions.
std::string cgns_type(BcKind k) {
  switch (k) {
    case BcKind::supersonic_inflow:
      return "BCInflowSupersonic";
    case BcKind::extrapolation:
      return "BCExtrapolate";
    case BcKind::tangent_wall:
      return "BCWallInviscid";
    default:
      return "BCSymmetryPlane";
  }
}

FlowConfig six_blocks(const fs::path& dir, bool as_cgns) {
  const grid::StructuredBlock ramp = grid::make_ramp(ramp_params());
  const int ic[4] = {0, 16, 32, 48}, jc[3] = {0, 8, 16};
  std::vector<grid::StructuredBlock> blocks;
  std::vector<std::vector<flow::BoundaryRegion>> bcs;
  grid::IndexTransform rotate;  // a's i along b's j, a's j along b's -i
  rotate.axis = {1, 0, 2};
  rotate.sign = {1, -1, 1};
  grid::IndexTransform flip;
  flip.sign = {-1, -1, 1};
  for (int bj = 0; bj < 2; ++bj)
    for (int bi = 0; bi < 3; ++bi) {
      const int n = int(blocks.size());
      const IndexBox box{{ic[bi], jc[bj], 0}, {ic[bi + 1], jc[bj + 1], 2}};
      grid::StructuredBlock b = grid::extract_cells(ramp, box, "part" + std::to_string(n + 1), n);
      grid::IndexTransform t;  // identity
      if (n == 1) t = rotate;
      if (n == 4) t = flip;
      std::vector<flow::BoundaryRegion> r;
      for (int s = 0; s < 6; ++s) {
        const Side side = Side(s);
        const int d = grid::side_dir(side);
        const bool on_parent = grid::side_is_high(side) ? box.hi[d] == ramp.cells()[d] : box.lo[d] == 0;
        if (!on_parent) continue;
        // The face's direction and sense in the reoriented block.
        const Side now = grid::side_of(t.axis[d], grid::side_is_high(side) != (t.sign[d] < 0));
        r.push_back({ramp_kind(side), now, IndexBox{}});
      }
      if (n == 1 || n == 4) b = grid::reoriented(b, t);
      for (flow::BoundaryRegion& x : r) x.cells = b.cell_box();
      blocks.push_back(std::move(b));
      bcs.push_back(std::move(r));
    }
  FlowConfig cfg = base_case();
  if (as_cgns) {
    // The same six blocks as a CGNS file with their Zone1to1 interfaces and BC patches; the case then
    // joins the blocks by the file alone (no automatic search).
    const std::vector<grid::BlockInterface> joins = grid::find_interfaces(blocks, nullptr, 1e-6);
    std::vector<grid::CgnsBoundaryPatch> patches;
    for (std::size_t n = 0; n < blocks.size(); ++n)
      for (const flow::BoundaryRegion& r : bcs[n]) {
        grid::CgnsBoundaryPatch p;
        p.zone = int(n);
        p.side = r.side;
        p.cells = r.cells;
        const int d = grid::side_dir(r.side);
        p.cells.lo[d] = grid::side_is_high(r.side) ? r.cells.hi[d] - 1 : 0;
        p.cells.hi[d] = p.cells.lo[d] + 1;
        p.name = std::string(name_of(r.kind)) + "_" + std::string(name_of(r.side));
        p.bc_type = cgns_type(r.kind);
        patches.push_back(p);
      }
    const fs::path file = dir / "six.cgns";
    grid::write_cgns_grid(file, blocks, joins, patches);
    const grid::CgnsGrid g = grid::read_cgns_grid(file);
    for (std::size_t n = 0; n < blocks.size(); ++n) {
      FlowBlockConfig b;
      b.source = BlockSource::cgns;
      b.cgns_file = file;
      b.cgns_zone = int(n) + 1;
      b.boundaries = coupling::cgns_boundary_regions(g, int(n), {}, file.string());
      cfg.blocks.push_back(b);
    }
    cfg.connectivity.automatic = false;
    return cfg;
  }
  const fs::path file = dir / "six.x";
  grid::write_plot3d_grid(file, blocks, grid::Plot3dFormat{});
  for (std::size_t n = 0; n < blocks.size(); ++n) {
    FlowBlockConfig b;
    b.source = BlockSource::plot3d;
    b.plot3d_file = file;
    b.plot3d_block = int(n) + 1;
    b.boundaries = bcs[n];
    cfg.blocks.push_back(b);
  }
  return cfg;
}

struct Solution {
  long steps = 0;
  double drop = 1.0;
  // Conserved state per cell, keyed by the cell centroid rounded to 1e-9 (any block layout maps onto it).
  std::map<std::tuple<long, long, long>, Vec5> cells;
};

Solution run(const FlowConfig& cfg, const std::string& name) {
  coupling::RunContext ctx;
  ctx.output_dir = fs::temp_directory_path() / ("ff_verify_multiblock_" + name);
  fs::remove_all(ctx.output_dir);
  fs::create_directories(ctx.output_dir);
  ctx.quiet = true;
  const coupling::FlowResult r = coupling::run_flow(cfg, ctx);
  Solution s;
  s.steps = r.steps;
  s.drop = r.residual_drop;
  for (const flow::FlowBlock& fb : r.blocks) {
    const auto n = fb.cells();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const Vec3 c = fb.metrics.centroid(i, j, k);
          s.cells[{std::lround(c.x * 1e9), std::lround(c.y * 1e9), std::lround(c.z * 1e9)}] =
              flow::get5(fb.q, i, j, k);
        }
  }
  return s;
}

double largest_difference(const Solution& a, const Solution& b) {
  EXPECT_EQ(a.cells.size(), b.cells.size());
  double worst = 0.0;
  for (const auto& [key, qa] : a.cells) {
    const auto it = b.cells.find(key);
    if (it == b.cells.end()) {
      ADD_FAILURE() << "a cell centroid of one layout is missing in the other";
      return INFINITY;
    }
    for (int c = 0; c < 5; ++c) worst = std::max(worst, std::abs(qa[c] - it->second[c]));
  }
  return worst;
}

TEST(MultiblockRamp, SixBlocksAndPiecesEqualOneBlock) {
  const fs::path dir = fs::temp_directory_path() / "ff_verify_multiblock_grids";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Solution one = run(one_block(), "one");
  ASSERT_LE(one.drop, 1e-12) << "the one-block ramp did not converge in " << one.steps << " steps";
  const Solution six = run(six_blocks(dir, false), "six");
  const Solution six_cgns = run(six_blocks(dir, true), "six_cgns");
  FlowConfig split = one_block();
  split.connectivity.max_piece_cells = 300;  // 1536 cells: 8 pieces
  const Solution pieces = run(split, "pieces");
  const double d_six = largest_difference(one, six), d_cgns = largest_difference(one, six_cgns),
               d_pieces = largest_difference(one, pieces);
  std::printf("largest difference from one block: six blocks %.3e, six CGNS zones %.3e, eight pieces %.3e\n",
              d_six, d_cgns, d_pieces);
  EXPECT_LE(d_six, 1e-10);
  EXPECT_LE(d_cgns, 1e-10);
  EXPECT_LE(d_pieces, 1e-10);
  RecordProperty("steps_one", int(one.steps));
  RecordProperty("steps_six", int(six.steps));
  RecordProperty("steps_pieces", int(pieces.steps));
  std::printf("steps to 12 orders: one block %ld, six blocks %ld, six CGNS zones %ld, eight pieces %ld\n",
              one.steps, six.steps, six_cgns.steps, pieces.steps);
  EXPECT_LE(double(six.steps), 1.10 * double(one.steps));
  EXPECT_LE(double(pieces.steps), 1.10 * double(one.steps));
}

}  // namespace
}  // namespace freeflight
