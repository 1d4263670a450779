// Overset assembly verification (issue 9 "Verification"; DESIGN.md "Overset assembly"): the decks of this
// folder run through deck::load_case and coupling::run_flow, as a user runs them.
//  1. free stream through a background box and an overlapping finer inner grid, fixed and turned 30 deg
//     (freestream_fixed.toml) and translating and rotating (freestream_moving.toml): every solving and
//     receiving cell keeps the free stream to 1e-12;
//  2. the supersonic ramp with a Cartesian patch across the shock (ramp_patch.toml): beta, M2, p2/p1
//     within the single-grid tolerances of verification/ramp, and at most 30 % more steps to converge
//     than the ramp alone (ramp_single.toml; issue 9 item 8);
//  3. the subsonic cylinder: the O-grid in Cartesian boxes (cylinder_overset.toml) against the O-grid
//     alone (cylinder_single.toml): wall cp within the discretisation error; the O-grid translating
//     through fixed boxes (cylinder_translating.toml) against the fixed O-grid with the boxes given the
//     opposite grid speed (cylinder_pinned.toml): differences reported and bounded;
//  4. the isentropic vortex from a coarse background through a finer moving box and out
//     (vortex_overset.toml) against one box at the finer spacing (vortex_single.toml): error at most 2x
//     the single grid's, observed order >= 1.8 (make verify).
// The tests read the assembly's iblank off the final blocks (FlowResult::blocks[b].grid.iblank()).
// Each writes report_overset_<case>.md in its build folder for scripts/verify-report.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "coupling/flow_checkpoint.hpp"
#include "coupling/flow_run.hpp"
#include "flow/gas.hpp"
#include "isentropic_vortex.hpp"
#include "overset_cases.hpp"
#include "shock_measure.hpp"

namespace freeflight::verification {
namespace {

namespace fs = std::filesystem;
using coupling::FlowConfig;
using coupling::FlowResult;

// ------------------------------------------------------------------------------------------- harness

// The composite field the ramp case measures: a background's non-solving cells take the patch's
// trilinear interpolant, which reproduces a linear field exactly (to round-off); solving cells keep
// their own values.
TEST(OversetHarness, CompositeReproducesALinearField) {
  FlowConfig cfg;
  cfg.freestream.mach = 0.5;
  const auto box = [](Vec3 lo, Vec3 hi, std::array<int, 3> n, const std::string& name, int index) {
    coupling::FlowBlockConfig b;
    b.source = coupling::BlockSource::box;
    b.box.lo = lo;
    b.box.hi = hi;
    b.box.cells = n;
    b.box.name = name;
    b.box.index = index;
    for (int s = 0; s < 6; ++s)
      b.boundaries.push_back({flow::BcKind::farfield, grid::Side(s), IndexBox{{0, 0, 0}, n}});
    return b;
  };
  cfg.blocks = {box({0, 0, 0}, {2, 2, 0.1}, {8, 8, 1}, "background", 0),
                box({0.5, 0.3, 0}, {1.5, 1.7, 0.1}, {10, 14, 1}, "patch", 1)};
  cfg.connectivity.automatic = false;
  coupling::FlowBlockSet set = coupling::build_flow_blocks(cfg);
  flow::FlowBlock& bg = set.local.at(0);
  flow::FlowBlock& patch = set.local.at(1);
  const auto linear = [](const Vec3& x) {
    return Vec5{1.0 + 0.1 * x.x - 0.2 * x.y, 0.3 * x.x, 0.1, 0.0, 2.0 + x.y};
  };
  for_each_index(patch.grid.cell_box(), [&](int i, int j, int k) {
    flow::put5(patch.q, i, j, k, linear(patch.metrics.centroid(i, j, k)));
  });
  long marked = 0;
  for_each_index(bg.grid.cell_box(), [&](int i, int j, int k) {
    const Vec3 c = bg.metrics.centroid(i, j, k);
    // Inside the patch's cell-centre range (0.55 ... 1.45, 0.35 ... 1.65): interpolation, no clamping.
    if (c.x > 0.55 && c.x < 1.45 && c.y > 0.35 && c.y < 1.65) {
      bg.grid.iblank()(i, j, k) = (i + j) % 2 ? grid::iblank_fringe : grid::iblank_hole;
      ++marked;
    }
    flow::put5(bg.q, i, j, k, Vec5{9, 9, 9, 9, 9});
  });
  ASSERT_GT(marked, 0);
  const flow::FlowBlock out = composite(bg, patch, cfg.blocks[1].box);
  for_each_index(bg.grid.cell_box(), [&](int i, int j, int k) {
    const Vec5 q = flow::get5(out.q, i, j, k);
    const Vec5 want = iblank_of(bg, i, j, k) == grid::iblank_active ? Vec5{9, 9, 9, 9, 9}
                                                                    : linear(bg.metrics.centroid(i, j, k));
    for (int e = 0; e < 5; ++e) EXPECT_NEAR(q[e], want[e], 1e-13) << i << " " << j << " " << e;
  });
}

// cp_at interpolates linearly between the wall cells, across the seam at +-pi too.
TEST(OversetHarness, WallCpInterpolationIsPeriodic) {
  std::map<double, double> cp;
  for (int n = 0; n < 8; ++n) cp[-M_PI + (n + 0.5) * M_PI / 4] = double(n);
  EXPECT_NEAR(cp_at(cp, -M_PI + M_PI / 4), 0.5, 1e-14);
  EXPECT_NEAR(cp_at(cp, -M_PI + (2 + 0.5) * M_PI / 4), 2.0, 1e-14);
  EXPECT_NEAR(cp_at(cp, M_PI), 3.5, 1e-14);  // between the last (7) and the first (0) across the seam
  EXPECT_NEAR(cp_at(cp, -M_PI), 3.5, 1e-14);
  std::map<double, double> shifted = cp;
  for (auto& [t, c] : shifted) c += 0.25;
  EXPECT_NEAR(max_cp_difference(shifted, cp), 0.25, 1e-14);
  EXPECT_NEAR(rms_cp_difference(shifted, cp), 0.25, 1e-14);
}

// ------------------------------------------------------------------------------------------ free stream

struct FreeStreamOutcome {
  double deviation = 0.0;  // largest relative deviation from the free stream, solving and receiving cells
  IblankCount cells;       // over all blocks
  IblankCount background;  // of block 0
  double vertex_move = 0.0;
  long steps = 0;
};

FreeStreamOutcome free_stream(const std::string& deck) {
  const FlowConfig cfg = load_overset_deck(deck);
  EXPECT_TRUE(cfg.overset.enabled) << deck << " has no [overset]";
  const FlowResult r = run_case(cfg, cfg.title);
  const double gamma = cfg.freestream.gamma;
  const Vec5 q_inf = flow::to_conserved(coupling::freestream_state(cfg.freestream), gamma);
  const double scale[5] = {1.0, 1.0, 1.0, 1.0, q_inf[4]};
  FreeStreamOutcome out;
  out.steps = r.steps;
  out.background = count_iblank(r.blocks.at(0));
  for (const flow::FlowBlock& fb : r.blocks) {
    const IblankCount c = count_iblank(fb);
    out.cells.active += c.active;
    out.cells.receivers += c.receivers;
    out.cells.holes += c.holes;
    for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
      if (iblank_of(fb, i, j, k) == grid::iblank_hole) return;
      for (int e = 0; e < 5; ++e)
        out.deviation = std::max(out.deviation, std::abs(fb.q(i, j, k, e) - q_inf[e]) / scale[e]);
    });
    for_each_index(fb.grid.vertex_box(), [&](int i, int j, int k) {
      const Vec3 x0{fb.vertices0(i, j, k, 0), fb.vertices0(i, j, k, 1), fb.vertices0(i, j, k, 2)};
      out.vertex_move = std::max(out.vertex_move, norm(fb.grid.vertex(i, j, k) - x0));
    });
  }
  fmt::print(
      "{}: {} steps; {} solving, {} receiving, {} hole cells; largest deviation from the free stream "
      "{:.3e} (relative); largest vertex displacement {:.3f}\n",
      deck, out.steps, out.cells.active, out.cells.receivers, out.cells.holes, out.deviation,
      out.vertex_move);
  std::ofstream md("report_overset_" + cfg.title + ".md");
  md << "## Overset free stream: " << deck << "\n\n"
     << out.steps << " BDF2 steps; " << out.cells.active << " solving, " << out.cells.receivers
     << " receiving and " << out.cells.holes << " hole cells; largest deviation from the free stream "
     << out.deviation << " (relative; bound 1e-12).\n";
  return out;
}

// Why 1e-12: as verification/freestream (round-off of the face-flux sums carried by the implicit steps,
// ~1e-15 after 50 steps), plus the interpolation: trilinear weights that sum to one to round-off
// reproduce a uniform donor field to ~1e-16. A weight sum off by 1e-6 (a Newton inversion stopped
// early) shows up as a 1e-6 deviation in the first step.
constexpr double free_stream_tolerance = 1e-12;

TEST(OversetFreeStream, FixedCubeTurned30Degrees) {
  const FreeStreamOutcome o = free_stream("freestream_fixed.toml");
  EXPECT_EQ(o.steps, 20);
  EXPECT_GT(o.cells.receivers, 0) << "no receivers: the grids were not assembled";
  // The cube's edge and corner cells (two layers from two faces) are holes; the background receives
  // under the cube's field (`freeflight grid freestream_fixed.toml`: 14 background receivers, 3072 cube
  // receivers, 832 cube holes).
  EXPECT_GT(o.cells.holes, 0);
  EXPECT_GT(o.background.receivers, 0) << "the background must receive from the finer cube";
  EXPECT_LT(o.deviation, free_stream_tolerance);
}

TEST(OversetFreeStream, TranslatingRotatingInnerBox) {
  const FreeStreamOutcome o = free_stream("freestream_moving.toml");
  EXPECT_EQ(o.steps, 20);
  EXPECT_GT(o.cells.receivers, 0);
  EXPECT_GT(o.cells.holes, 0);
  EXPECT_GT(o.vertex_move, 0.3);  // 0.8 rad about an axis near the box's centre and 0.36 of translation
  EXPECT_LT(o.deviation, free_stream_tolerance);
}

// ------------------------------------------------------------------------------------------------ ramp

const fs::path exact_csv =
    fs::path(FREEFLIGHT_REFERENCE_DIR) / "oblique_shock/oblique_shock_exact_gamma1.4.csv";

struct RampRun {
  FlowResult result;
  long steps_to_4_orders = -1;
  RampMeasurement m;
  double seconds = 0.0;
};

RampRun ramp_run(const FlowConfig& cfg, const std::string& tag) {
  RampRun rr;
  RunOptions o;
  o.progress = [&](const coupling::ProgressInfo& p) {
    if (rr.steps_to_4_orders < 0 && p.residual >= 0.0 && p.residual <= 1e-4) rr.steps_to_4_orders = p.step;
  };
  const auto t0 = std::chrono::steady_clock::now();
  rr.result = run_case(cfg, tag, o);
  rr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double gamma = cfg.freestream.gamma;
  const ObliqueShock ex = oblique_shock_from_table(exact_csv, 2.0, 15.0);
  const flow::FlowBlock field =
      rr.result.blocks.size() > 1
          ? composite(rr.result.blocks.at(0), rr.result.blocks.at(1), cfg.blocks.at(1).box)
          : rr.result.blocks.at(0);
  rr.m = measure_ramp(field, gamma, ShockField::mach_relative, 2.0, 1.0 / gamma, ex.beta_deg);
  return rr;
}

// The shock angle (deg) of the least-squares line x = a + b y through the points with y in [y0, y1].
double beta_of_points(const std::vector<ShockPoint>& pts, double y0, double y1) {
  double n = 0, sy = 0, sx = 0, syy = 0, sxy = 0;
  for (const ShockPoint& p : pts) {
    if (p.y < y0 || p.y > y1) continue;
    n += 1;
    sy += p.y;
    sx += p.x;
    syy += p.y * p.y;
    sxy += p.x * p.y;
  }
  const double b = (n * sxy - sx * sy) / (n * syy - sy * sy);
  return std::atan(1.0 / b) * 180.0 / M_PI;
}

// Runs the ramp alone and with the patch, `scale` times the decks' cells in i and j (both grids).
void check_ramp(int scale, const std::string& tag) {
  const auto refined = [&](const std::string& deck) {
    FlowConfig c = load_overset_deck(deck);
    for (coupling::FlowBlockConfig& b : c.blocks) {
      std::array<int, 3> n = b.source == coupling::BlockSource::ramp ? b.ramp.cells : b.box.cells;
      n[0] *= scale;
      n[1] *= scale;
      set_cells(b, n);
    }
    return c;
  };
  const ObliqueShock ex = oblique_shock_from_table(exact_csv, 2.0, 15.0);
  const RampRun s = ramp_run(refined("ramp_single.toml"), tag + "_single");
  fmt::print("{} ramp alone: {} steps ({} to 4 orders)\n", tag, s.result.steps, s.steps_to_4_orders);
  const FlowConfig patch = refined("ramp_patch.toml");
  const RampRun o = ramp_run(patch, tag + "_patch");
  const IblankCount ramp_cells = count_iblank(o.result.blocks.at(0));
  const IblankCount patch_cells = count_iblank(o.result.blocks.at(1));
  std::ofstream md("report_overset_ramp_" + tag + ".md");
  md << "## Overset ramp (" << tag << "): the ramp grid with a Cartesian patch across the shock\n\n"
     << fmt::format("Exact: beta {:.4f} deg, M2 {:.5f}, p2/p1 {:.5f}.\n\n", ex.beta_deg, ex.mach2, ex.p2_p1)
     << "| grids | steps to 12 orders | steps to 4 orders | wall (s) | beta 2 lines | beta LSQ | M2 | p2/p1 "
        "|\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, r] : {std::pair{"ramp alone", &s}, std::pair{"ramp + patch", &o}}) {
    fmt::print(
        "{} {}: {} steps ({} to 4 orders), residual {:.2e}, {:.1f} s; beta {:.3f} / {:.3f} deg, M2 {:.5f} "
        "({:+.3f} %), p2/p1 {:.5f} ({:+.3f} %)\n",
        tag, name, r->result.steps, r->steps_to_4_orders, r->result.residual_drop, r->seconds,
        r->m.beta_two_line, r->m.beta_lsq, r->m.mach2, 100.0 * (r->m.mach2 / ex.mach2 - 1.0), r->m.p2_p1,
        100.0 * (r->m.p2_p1 / ex.p2_p1 - 1.0));
    md << fmt::format(
        "| {} | {} | {} | {:.1f} | {:.3f} | {:.3f} | {:.5f} ({:+.2f} %) | {:.5f} ({:+.2f} %) |\n", name,
        r->result.steps, r->steps_to_4_orders, r->seconds, r->m.beta_two_line, r->m.beta_lsq, r->m.mach2,
        100.0 * (r->m.mach2 / ex.mach2 - 1.0), r->m.p2_p1, 100.0 * (r->m.p2_p1 / ex.p2_p1 - 1.0));
  }
  for (const auto& [name, r] : {std::pair{"ramp alone", &s}, std::pair{"ramp + patch", &o}}) {
    std::string pts;
    for (const ShockPoint& q : r->m.points) pts += fmt::format(" ({:.3f}, {:.4f})", q.y, q.x);
    fmt::print("{} {}: shock points (y, x):{}\n", tag, name, pts);
  }
  fmt::print("{}: ramp grid {} solving, {} receiving, {} holes; patch {} solving, {} receiving\n", tag,
             ramp_cells.active, ramp_cells.receivers, ramp_cells.holes, patch_cells.active,
             patch_cells.receivers);
  md << fmt::format(
      "\nRamp grid: {} solving, {} receiving, {} hole cells; patch: {} solving, {} receiving.\n",
      ramp_cells.active, ramp_cells.receivers, ramp_cells.holes, patch_cells.active, patch_cells.receivers);
  // The patch must take part: the ramp grid's cells under it do not solve.
  EXPECT_GT(ramp_cells.receivers + ramp_cells.holes, 0);
  EXPECT_GT(patch_cells.receivers, 0);
  // verification/ramp's tolerances: 0.5 deg and 1 % are several times the spread of a shock smeared over
  // 3-4 cells of the ramp grid (on the CI grid a cell at y = 0.5 is ~1.2 deg); the patch is finer, so
  // an overset solution that is right is inside them with room to spare.
  for (const RampRun* r : {&s, &o}) {
    EXPECT_FALSE(r->result.target_missed) << r->result.stop_reason;
    EXPECT_NEAR(r->m.mach2 / ex.mach2, 1.0, 0.01);
    EXPECT_NEAR(r->m.p2_p1 / ex.p2_p1, 1.0, 0.01);
  }
  EXPECT_NEAR(s.m.beta_lsq, ex.beta_deg, 0.5);
  EXPECT_NEAR(s.m.beta_two_line, ex.beta_deg, 0.5);
  // With the patch, the lines y = 0.4 ... 0.7 lie in its solving region and y <= 0.3 in the ramp grid's.
  // Each grid places the shock with its own offset (the patch's sharper shock sits 0.4 of its cells
  // downstream of the ramp grid's smeared one), so a line through points of both grids (the two-line
  // measure: y = 0.3 and 0.6) mixes the offsets into the angle. The shock's angle is that of the points
  // in one grid: least squares through the patch's.
  const double beta_patch = beta_of_points(o.m.points, 0.35, 0.75);
  fmt::print("{} ramp + patch: beta through the patch's shock points {:.3f} deg (exact {:.3f})\n", tag,
             beta_patch, ex.beta_deg);
  md << fmt::format("\nbeta through the patch's shock points (y = 0.4 ... 0.7): {:.3f} deg.\n", beta_patch);
  EXPECT_NEAR(beta_patch, ex.beta_deg, 0.5);
  // Issue 9 item 8: at most 30 % more steps than the same flow on one grid, to the same residual drop
  // (12 orders, the decks' residual_orders; measured on main for the ramp alone: 385 steps on the CI
  // grid, 52 to 4 orders). The steps to 4 orders are reported only: the CFL schedule (10, 40 from step
  // 20, 200 from step 60) makes so early a count jump with a few steps either way.
  EXPECT_LE(double(o.result.steps), 1.3 * double(s.result.steps));
  ::testing::Test::RecordProperty("steps_single", int(s.result.steps));
  ::testing::Test::RecordProperty("steps_overset", int(o.result.steps));
}

TEST(OversetRamp, PatchAcrossTheShockCi) { check_ramp(1, "ci"); }

// Twice the cells in i and j on both grids (199 x 50 x 2 would be the thesis grid's plane; 198 x 50 is
// that refinement of the CI grid).
TEST(OversetRamp, PatchAcrossTheShockFine) { check_ramp(2, "fine"); }

// -------------------------------------------------------------------------------------------- cylinder

constexpr double cylinder_mach = 0.3;

std::vector<std::size_t> ogrid_blocks(const FlowConfig& cfg) {
  std::vector<std::size_t> b;
  for (std::size_t n = 0; n < cfg.blocks.size(); ++n)
    if (cfg.blocks[n].source == coupling::BlockSource::cylinder_ogrid) b.push_back(n);
  return b;
}

// The O-grid blocks re-celled: `around` x `radial` for the whole O-grid, the wall spacing (a fraction of
// the radial extent) scaled with the circumferential spacing, as verification/loads does (0.16 / around
// out to 20);
// the Cartesian blocks' cells multiplied by `box_scale` in i and j.
void regrid_cylinder(FlowConfig& cfg, int around, int radial, int box_scale) {
  for (coupling::FlowBlockConfig& b : cfg.blocks) {
    if (b.source == coupling::BlockSource::cylinder_ogrid) {
      const double ratio = double(b.cylinder.cells[0]) / around;
      b.cylinder.wall_spacing *= ratio;
      set_cells(b, {around, radial, b.cylinder.cells[2]});
    } else {
      set_cells(b, {b.box.cells[0] * box_scale, b.box.cells[1] * box_scale, b.box.cells[2]});
    }
  }
}

struct CylinderRun {
  FlowResult result;
  std::map<double, double> cp;
};

CylinderRun cylinder_run(const FlowConfig& cfg, const std::string& tag) {
  CylinderRun c;
  c.result = run_case(cfg, tag);
  const std::vector<std::size_t> b = ogrid_blocks(cfg);
  c.cp = wall_cp(c.result, b, cfg.freestream.gamma, cylinder_mach);
  fmt::print("cylinder {}: {} steps, residual {:.2e}, {} wall cells\n", tag, c.result.steps,
             c.result.residual_drop, c.cp.size());
  return c;
}

// The O-grid alone on `around` x 2 `around` / 4 and on twice that: the coarse one's wall cp and the
// discretisation-error estimate (the largest cp difference between the two, at the coarse one's angles:
// with the error falling at least at first order, the coarse grid's error is at most about twice that
// difference and at least that difference's size; the overset solution is asked to be within it).
void check_cylinder(int around, const std::string& tag) {
  FlowConfig single = load_overset_deck("cylinder_single.toml");
  regrid_cylinder(single, around, around / 2, 1);
  FlowConfig single2 = single;
  regrid_cylinder(single2, 2 * around, around, 1);
  const CylinderRun s = cylinder_run(single, tag + "_single");
  const CylinderRun s2 = cylinder_run(single2, tag + "_single_fine");
  const double estimate = max_cp_difference(s.cp, s2.cp), estimate_rms = rms_cp_difference(s.cp, s2.cp);
  fmt::print("cylinder {}: discretisation estimate (O-grid alone, {} against {} around) {:.4f}, rms {:.4f}\n",
             tag, around, 2 * around, estimate, estimate_rms);
  FlowConfig ov = load_overset_deck("cylinder_overset.toml");
  regrid_cylinder(ov, around, ov.blocks.at(0).cylinder.cells[1] * around / 32, around / 32);
  const CylinderRun o = cylinder_run(ov, tag + "_overset");
  const double diff = max_cp_difference(o.cp, s.cp);
  const double rms = rms_cp_difference(o.cp, s.cp);
  IblankCount cells;
  for (const flow::FlowBlock& fb : o.result.blocks) {
    const IblankCount c = count_iblank(fb);
    cells.active += c.active;
    cells.receivers += c.receivers;
    cells.holes += c.holes;
  }
  fmt::print(
      "cylinder {}: wall cp, overset against the O-grid alone: largest difference {:.4f}, rms {:.4f}; "
      "discretisation estimate (O-grid {} against {} around) {:.4f}, rms {:.4f}; {} solving, {} receiving, "
      "{} "
      "holes\n",
      tag, diff, rms, around, 2 * around, estimate, estimate_rms, cells.active, cells.receivers, cells.holes);
  std::ofstream md("report_overset_cylinder_" + tag + ".md");
  md << fmt::format(
      "## Overset cylinder ({}), Mach 0.3\n\nWall cp of the O-grid in Cartesian boxes against the O-grid "
      "alone ({} cells around): largest difference {:.4f}, rms {:.4f}. Discretisation-error estimate (the "
      "O-grid alone on {} against {} around): largest {:.4f}, rms {:.4f}. Steps: {} (overset), {} (alone).\n",
      tag, around, diff, rms, around, 2 * around, estimate, estimate_rms, o.result.steps, s.result.steps);
  for (const CylinderRun* r : {&s, &s2, &o}) EXPECT_FALSE(r->result.target_missed) << r->result.stop_reason;
  EXPECT_EQ(o.cp.size(), std::size_t(around));
  EXPECT_GT(cells.holes, 0) << "no holes: the box cells inside the cylinder must be blanked";
  EXPECT_GT(cells.receivers, 0);
  EXPECT_LE(diff, estimate);
  EXPECT_LE(rms, estimate_rms);
  // The steps are reported, not checked: the two cases are different grids (other cells, another far
  // field), so their step counts are no measure of the overset coupling (the ramp case checks that).
}

TEST(OversetCylinder, SurfacePressureAgainstTheOGridAloneCi) { check_cylinder(32, "ci"); }
TEST(OversetCylinder, SurfacePressureAgainstTheOGridAloneFine) { check_cylinder(64, "fine"); }

// The pinned/translating pair: the wall pressure of the same O-grid cell at the same time. The two runs
// solve one problem in two frames; they differ only where the grids differ: the O-grid sits at another
// place in the boxes (translating) and the assembly changes every step, and the boxes' cells see the
// body pass (the interpolation and the boxes' discretisation error move with it). A bound of the steady
// case's discretisation estimate (verification/overset CI: the O-grid alone on 32 and 64 around) is what
// "the same solution to discretisation error" means here.
void check_pair(int scale, const std::string& tag, double bound, double bound_rms) {
  FlowConfig tr = load_overset_deck("cylinder_translating.toml");
  FlowConfig pin = load_overset_deck("cylinder_pinned.toml");
  for (FlowConfig* c : {&tr, &pin}) {
    regrid_cylinder(*c, 32 * scale, c->blocks.at(0).cylinder.cells[1] * scale, scale);
    c->time.steps *= scale;
    c->time.controls.dt /= scale;
  }
  const FlowResult a = run_case(tr, tag + "_translating");
  const FlowResult b = run_case(pin, tag + "_pinned");
  const flow::FlowBlock& oa = a.blocks.at(0);
  const flow::FlowBlock& ob = b.blocks.at(0);
  const double gamma = tr.freestream.gamma, q_inf = 0.5 * cylinder_mach * cylinder_mach;
  double worst = 0.0, rms = 0.0, moved = 0.0, moved_pinned = 0.0;
  const int n = oa.cells()[0];
  for (int i = 0; i < n; ++i) {
    const double pa = flow::to_primitive(flow::get5(oa.q, i, 0, 0), gamma)[4];
    const double pb = flow::to_primitive(flow::get5(ob.q, i, 0, 0), gamma)[4];
    worst = std::max(worst, std::abs(pa - pb) / q_inf);
    rms += std::pow((pa - pb) / q_inf, 2);
  }
  rms = std::sqrt(rms / n);
  for_each_index(oa.grid.vertex_box(), [&](int i, int j, int k) {
    const Vec3 x0{oa.vertices0(i, j, k, 0), oa.vertices0(i, j, k, 1), oa.vertices0(i, j, k, 2)};
    moved = std::max(moved, norm(oa.grid.vertex(i, j, k) - x0));
    const Vec3 y0{ob.vertices0(i, j, k, 0), ob.vertices0(i, j, k, 1), ob.vertices0(i, j, k, 2)};
    moved_pinned = std::max(moved_pinned, norm(ob.grid.vertex(i, j, k) - y0));
  });
  fmt::print(
      "cylinder pair {}: {} and {} steps to t = {:.2f}; O-grid moved {:.3f} (translating), {:.3f} (pinned); "
      "wall cp difference: largest {:.4f}, rms {:.4f} (bounds {:.4f}, {:.4f})\n",
      tag, a.steps, b.steps, a.time, moved, moved_pinned, worst, rms, bound, bound_rms);
  std::ofstream md("report_overset_cylinder_pair_" + tag + ".md");
  md << fmt::format(
      "## Overset cylinder, pinned / translating pair ({})\n\nThe O-grid at Mach 0.3 through still air, "
      "{} BDF2 steps to t = {:.2f}: translating through fixed boxes (moved {:.3f}) against fixed with the "
      "boxes given the opposite grid speed. Wall cp difference, cell by cell: largest {:.4f}, rms {:.4f} "
      "(bounds {:.4f}, {:.4f}).\n",
      tag, a.steps, a.time, moved, worst, rms, bound, bound_rms);
  EXPECT_EQ(a.steps, tr.time.steps);
  EXPECT_EQ(b.steps, pin.time.steps);
  EXPECT_NEAR(moved, 0.3 * a.time, 1e-9);  // the translating O-grid's vertices travel with it...
  EXPECT_LE(moved_pinned, 1e-12);          // ...the pinned one's stay
  EXPECT_LE(worst, bound);
  EXPECT_LE(rms, bound_rms);
}

// The bounds: the steady case's discretisation estimate at the same O-grid resolution, largest and rms
// wall-cp difference between the O-grid alone on 32 and 64 around (OversetCylinder.*Ci prints it;
// measured on main: 0.8932 and 0.5126, dominated by the rear stagnation region, where the coarse grid's
// dissipation lowers the pressure most), and on 64 and 128 around for the fine pair (*Fine; measured:
// 0.2292 and 0.1266, a factor 3.9 and 4.0 below: second order).
// A moving overset run stopped half way and restarted from its checkpoint continues bit for bit: the
// restart assembles the grids anew at the checkpoint's poses, with no history of donors to walk from.
TEST(OversetCylinder, TranslatingRestartIsBitForBit) {
  FlowConfig cfg = load_overset_deck("cylinder_translating.toml");
  cfg.time.steps = 12;
  const FlowResult straight = run_case(cfg, "restart_straight");
  FlowConfig half = cfg;
  half.time.steps = 6;
  run_case(half, "restart_split");
  RunOptions o;
  o.restart_from = case_dir("restart_split") / (cfg.output.stem + ".checkpoint");
  o.keep_dir = true;
  const FlowResult continued = run_case(cfg, "restart_split", o);
  ASSERT_EQ(continued.steps, 12);
  ASSERT_EQ(straight.blocks.size(), continued.blocks.size());
  for (std::size_t b = 0; b < straight.blocks.size(); ++b) {
    EXPECT_TRUE(straight.blocks[b].q.storage() == continued.blocks[b].q.storage()) << "block " << b;
    EXPECT_TRUE(straight.blocks[b].grid.iblank().storage() == continued.blocks[b].grid.iblank().storage())
        << "block " << b;
  }
}

TEST(OversetCylinder, PinnedTranslatingPairCi) { check_pair(1, "ci", 0.8932, 0.5126); }
TEST(OversetCylinder, PinnedTranslatingPairFine) { check_pair(2, "fine", 0.2292, 0.1266); }

// ---------------------------------------------------------------------------------------------- vortex

// Yee's vortex of vortex_overset.toml: beta 5, core radius 1, convected at the free stream's Mach 0.5 in
// +x from x = -3.75 (frame C is the inertial frame in these decks).
IsentropicVortex deck_vortex(const FlowConfig& cfg) {
  IsentropicVortex v;
  v.gamma = cfg.freestream.gamma;
  const Vec5 w = coupling::freestream_state(cfg.freestream);
  v.stream = flow::velocity_of(w);
  v.centre0 = {-3.75, 0.0, 0.0};
  return v;
}

struct VortexOutcome {
  double l2 = 0.0, linf = 0.0;
  double edge = 0.0;  // largest |rho_exact - 1| over the background's boundary cells at the end
  long steps = 0;
  double time = 0.0;
  IblankCount cells;
};

void set_exact(flow::FlowBlock& fb, const IsentropicVortex& v, double t) {
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    flow::put5(fb.q, i, j, k, flow::to_conserved(v.primitive(fb.metrics.centroid(i, j, k), t), v.gamma));
  });
}

// Refines the deck by 2^level (cells in i and j, dt, steps), starts it from the exact vortex (one step
// run, its checkpoint's two time levels replaced by the exact vortex at t = 0 and t = dt, restarted), and
// measures the density error over every solving cell at the end.
VortexOutcome vortex_case(const std::string& deck, int level, const std::string& tag) {
  FlowConfig cfg = load_overset_deck(deck);
  const int f = 1 << level;
  for (coupling::FlowBlockConfig& b : cfg.blocks)
    set_cells(b, {b.box.cells[0] * f, b.box.cells[1] * f, b.box.cells[2]});
  cfg.time.steps *= f;
  cfg.time.controls.dt /= f;
  const IsentropicVortex v = deck_vortex(cfg);

  FlowConfig first = cfg;
  first.time.steps = 1;
  const FlowResult r1 = run_case(first, tag);
  const fs::path ckpt = case_dir(tag) / (cfg.output.stem + ".checkpoint");
  coupling::FlowCheckpoint cp = coupling::read_flow_checkpoint(ckpt);
  coupling::FlowBlockSet at0 =
      coupling::build_flow_blocks(cfg);  // the grids at t = 0 (the poses are identity)
  for (std::size_t b = 0; b < r1.blocks.size(); ++b) {
    flow::FlowBlock now = r1.blocks[b];
    set_exact(now, v, r1.time);
    cp.q.at(b).assign(now.q.storage().begin(), now.q.storage().end());
    flow::FlowBlock before = at0.local.at(b);
    set_exact(before, v, 0.0);
    cp.q_prev.at(b).assign(before.q.storage().begin(), before.q.storage().end());
  }
  cp.meta.stop_reason.clear();
  coupling::write_flow_checkpoint(ckpt, cp);

  RunOptions o;
  o.restart_from = ckpt;
  o.keep_dir = true;
  const FlowResult r = run_case(cfg, tag, o);
  VortexOutcome out;
  out.steps = r.steps;
  out.time = r.time;
  double vol = 0.0;
  for (std::size_t b = 0; b < r.blocks.size(); ++b) {
    const flow::FlowBlock& fb = r.blocks[b];
    const IblankCount c = count_iblank(fb);
    out.cells.active += c.active;
    out.cells.receivers += c.receivers;
    out.cells.holes += c.holes;
    const auto n = fb.cells();
    for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
      const double exact = v.primitive(fb.metrics.centroid(i, j, k), r.time)[0];
      if (b == 0 && (i == 0 || j == 0 || i == n[0] - 1 || j == n[1] - 1))
        out.edge = std::max(out.edge, std::abs(exact - 1.0));
      if (iblank_of(fb, i, j, k) != grid::iblank_active) return;
      const double e = fb.q(i, j, k, 0) - exact;
      const double w = fb.metrics.volume(i, j, k);
      out.l2 += w * e * e;
      vol += w;
      out.linf = std::max(out.linf, std::abs(e));
    });
  }
  out.l2 = std::sqrt(out.l2 / vol);
  fmt::print(
      "vortex {} level {}: {} steps to t = {:.3f}; density error L2 {:.4e} Linf {:.4e} ({} solving, {} "
      "receiving, {} hole cells; exact vortex at the far field {:.1e})\n",
      deck, level, out.steps, out.time, out.l2, out.linf, out.cells.active, out.cells.receivers,
      out.cells.holes, out.edge);
  return out;
}

void expect_vortex_run(const VortexOutcome& o, long steps, double t_end) {
  EXPECT_EQ(o.steps, steps);
  EXPECT_NEAR(o.time, t_end, 1e-9);
  // The far field sees the free stream: the isolated vortex is the exact solution (see the deck).
  EXPECT_LT(o.edge, 1e-8);
  ASSERT_TRUE(std::isfinite(o.l2));
}

// Measured on main (one box, Roe, van Albada, 45 BDF2 steps): 1.2730e-2 at the spacing 1/3 (level 0),
// 2.6506e-3 at 1/6 (level 1: order 2.26); 2.5299e-2 at 2/3 (the same 45 steps: order 1.0 from 2/3 to 1/3,
// level 0 is not yet in the asymptotic range, 3 cells per core radius). The check allows 10 % for
// changes of the numerics that leave the case sound.
constexpr double single_l2_level0 = 1.2730e-2;

// The single grid alone (runs on main before the overset code): the harness's start from the exact
// vortex and its error measure.
TEST(OversetVortex, SingleGridReference) {
  const VortexOutcome s = vortex_case("vortex_single.toml", 0, "vortex_single0");
  expect_vortex_run(s, 45, 15.0);
  EXPECT_NEAR(s.l2 / single_l2_level0, 1.0, 0.1);
}

// CI: the overset case at level 0 against the single grid at the finer spacing (1/3).
// Why 2x (the figure): the vortex spends about 1/3 of its path with its core in the coarser
// background (spacing 1/2: 2.25 times the error growth of the finer spacing at second order, about 1.5
// times at level 0, which is pre-asymptotic) and 2/3 in the finer box, so the accumulated error is
// about 1.4 x the single grid's (1.2 x at level 0) if the interpolation at the overset boundaries adds
// little; more than 2x is an interpolation (or fringe) error of its own.
TEST(OversetVortex, CoarseBackgroundFinerMovingBoxCi) {
  const VortexOutcome o = vortex_case("vortex_overset.toml", 0, "vortex_overset0");
  const VortexOutcome s = vortex_case("vortex_single.toml", 0, "vortex_single0");
  expect_vortex_run(o, 45, 15.0);
  EXPECT_GT(o.cells.receivers, 0);
  EXPECT_GT(o.cells.holes, 0);
  fmt::print("vortex level 0: overset / single-grid L2 error {:.3f}\n", o.l2 / s.l2);
  std::ofstream md("report_overset_vortex_ci.md");
  md << fmt::format(
      "## Overset isentropic vortex (CI)\n\nDensity error L2 at t = 15: overset {:.4e}, one grid at the "
      "finer "
      "spacing {:.4e}: ratio {:.3f} (bound 2).\n",
      o.l2, s.l2, o.l2 / s.l2);
  EXPECT_LE(o.l2, 2.0 * s.l2);
}

// make verify: three levels (the finer spacing 1/3, 1/6, 1/12): the observed order of the overset error
// on the finer pair at least 1.8 (second order in space and time; the margin allows the limiter's
// clipping of the extrema; the single grid's 2.26 from level 0 to 1 shows level 0 is pre-asymptotic, so
// the coarser pair is reported, not checked). Against the single grids on levels 0 and 1: the vortex ends
// its path in the background, 1.5 times coarser, whose own single-grid error is 1.6 (level 0) and 2.7
// (level 1) times the finer grid's, so the issue's "at most 2x the single-grid error on the finer
// spacing" holds on level 0 only (checked by the CI test) and is reported here; what the overset
// boundaries and the moving assembly add shows against the single grid at the background's spacing:
// at most 25 % more (measured: 0.2 % and 12 %; with the box held still the overset error is 18 % and
// 25 % below it).
TEST(OversetVortex, OrderOnThreeLevels) {
  std::vector<VortexOutcome> o, s;
  for (int l = 0; l < 3; ++l) {
    o.push_back(vortex_case("vortex_overset.toml", l, fmt::format("vortex_overset{}", l)));
    expect_vortex_run(o.back(), 45L << l, 15.0);
  }
  std::vector<VortexOutcome> c;
  for (int l = 0; l < 2; ++l) {
    s.push_back(vortex_case("vortex_single.toml", l, fmt::format("vortex_single{}", l)));
    c.push_back(vortex_case("vortex_single_coarse.toml", l, fmt::format("vortex_single_coarse{}", l)));
  }
  std::ofstream md("report_overset_vortex_order.md");
  md << "## Overset isentropic vortex, three levels\n\n| finer spacing | steps | overset L2 | order | one "
        "grid "
        "at the finer spacing | ratio | one grid at the background's spacing | ratio |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (int l = 0; l < 3; ++l) {
    const double p = l ? std::log2(o[l - 1].l2 / o[l].l2) : 0.0;
    md << fmt::format("| 1/{} | {} | {:.4e} | {} | {} | {} | {} | {} |\n", 3 << l, o[l].steps, o[l].l2,
                      l ? fmt::format("{:.3f}", p) : "", l < 2 ? fmt::format("{:.4e}", s[l].l2) : "",
                      l < 2 ? fmt::format("{:.3f}", o[l].l2 / s[l].l2) : "",
                      l < 2 ? fmt::format("{:.4e}", c[l].l2) : "",
                      l < 2 ? fmt::format("{:.3f}", o[l].l2 / c[l].l2) : "");
    if (l) fmt::print("vortex: observed order level {} -> {}: {:.3f}\n", l - 1, l, p);
    if (l < 2)
      fmt::print(
          "vortex level {}: overset / one grid at the finer spacing {:.3f}, at the background's {:.3f}\n", l,
          o[l].l2 / s[l].l2, o[l].l2 / c[l].l2);
  }
  EXPECT_GE(std::log2(o[1].l2 / o[2].l2), 1.8);
  for (int l = 0; l < 2; ++l) EXPECT_LE(o[l].l2, 1.25 * c[l].l2) << "level " << l;
}

}  // namespace
}  // namespace freeflight::verification
