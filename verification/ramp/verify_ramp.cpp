// Supersonic compression ramp (issue 3 "Verification"; thesis §3.2, Table 3): Mach 2.0 relative to the
// grid over a 15 deg ramp, in three frames (mesh Mach, air Mach) = (0, 2.0), (0.5, 1.5), (1.5, 0.5), the
// mesh moving upstream. Each run converges; the shock angle, the Mach number behind the shock and the
// pressure ratio, measured from the solution (shock_measure.hpp), match the exact weak oblique shock; and
// the three frames, one problem, give the same relative-Mach field to 1e-8 once converged to round-off.
// Plus the side-by-side run with the OpenFOAM peer (peer.toml; scripts/compare-peer).
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "case/case.hpp"
#include "coupling/flow_run.hpp"
#include "flow/gas.hpp"
#include "shock_measure.hpp"

namespace freeflight::verification {
namespace {

namespace fs = std::filesystem;

const fs::path deck_dir = FREEFLIGHT_RAMP_DIR;
const fs::path exact_csv =
    fs::path(FREEFLIGHT_REFERENCE_DIR) / "oblique_shock/oblique_shock_exact_gamma1.4.csv";

ObliqueShock exact() { return oblique_shock_from_table(exact_csv, 2.0, 15.0); }

// The deck, on another grid when `cells` is given (its boundaries are whole faces: re-boxed).
coupling::FlowConfig load_deck(const std::string& name, std::optional<std::array<int, 3>> cells = {}) {
  const deck::Case c = deck::load_case(deck_dir / name);
  coupling::FlowConfig cfg = *c.flow;
  if (cells) {
    coupling::FlowBlockConfig& b = cfg.blocks.at(0);
    b.ramp.cells = *cells;
    for (flow::BoundaryRegion& r : b.boundaries) r.cells = IndexBox{{0, 0, 0}, *cells};
  }
  return cfg;
}

struct FrameRun {
  coupling::FlowResult result;
  long steps_to_4_orders = -1;  // first step with the L2 residual 1e-4 of the first step's
  double seconds_to_4_orders = -1.0;
  double cpu_seconds_to_4_orders = -1.0;  // process CPU time (the machine may be shared)
  double cpu_seconds = 0.0;
  double orders = 0.0;
  double mach_relative = 0.0;  // of the free stream relative to the grid
  RampMeasurement m;
};

FrameRun run_case(const coupling::FlowConfig& cfg, const std::string& tag, ShockField field) {
  coupling::RunContext ctx;
  ctx.output_dir = fs::current_path() / ("ramp_" + tag);
  fs::remove_all(ctx.output_dir);
  fs::create_directories(ctx.output_dir);
  ctx.quiet = true;
  FrameRun fr;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  const auto cpu = [&] { return double(std::clock() - c0) / CLOCKS_PER_SEC; };
  ctx.progress = [&](const coupling::ProgressInfo& p) {
    if (fr.steps_to_4_orders < 0 && p.residual >= 0.0 && p.residual <= 1e-4) {
      fr.steps_to_4_orders = p.step;
      fr.seconds_to_4_orders = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fr.cpu_seconds_to_4_orders = cpu();
    }
  };
  fr.result = coupling::run_flow(cfg, ctx);
  fr.cpu_seconds = cpu();
  fr.orders = -std::log10(fr.result.residual_drop);
  const double gamma = cfg.freestream.gamma;
  const Vec5 w_inf = coupling::freestream_state(cfg.freestream);
  fr.mach_relative = norm(flow::velocity_of(w_inf) - cfg.blocks.at(0).motion.velocity);
  fr.m = measure_ramp(fr.result.blocks.at(0), gamma, field, fr.mach_relative, 1.0 / gamma, exact().beta_deg);
  return fr;
}

void print(const std::string& tag, const FrameRun& r, const ObliqueShock& ex) {
  fmt::print(
      "{}: {} steps, {:.1f} s wall ({:.1f} s CPU), residual down {:.2f} orders; 4 orders at step {} after "
      "{:.2f} s "
      "wall ({:.2f} s CPU)\n",
      tag, r.result.steps, r.result.wall_seconds, r.cpu_seconds, r.orders, r.steps_to_4_orders,
      r.seconds_to_4_orders, r.cpu_seconds_to_4_orders);
  fmt::print("  shock x at y = 0.2 ... 0.7:");
  for (const ShockPoint& p : r.m.points) fmt::print(" {:.5f}", p.x);
  fmt::print(
      "\n  beta: two lines {:.3f} deg ({:+.3f}), LSQ {:.3f} ({:+.3f}, x0 {:+.4f}), through corner {:.3f}\n",
      r.m.beta_two_line, r.m.beta_two_line - ex.beta_deg, r.m.beta_lsq, r.m.beta_lsq - ex.beta_deg,
      r.m.x0_lsq, r.m.beta_corner);
  fmt::print("  M2 {:.5f} ({:+.3f} %, range {:.4f} ... {:.4f}), p2/p1 {:.5f} ({:+.3f} %), {} region cells\n",
             r.m.mach2, 100.0 * (r.m.mach2 / ex.mach2 - 1.0), r.m.mach2_min, r.m.mach2_max, r.m.p2_p1,
             100.0 * (r.m.p2_p1 / ex.p2_p1 - 1.0), r.m.region_cells);
}

// The exact values the checks use are the reference table's, and that table is the weak root of the
// theta-beta-M relation (checked here to its printed digits).
TEST(RampExact, TableIsTheWeakObliqueShock) {
  const ObliqueShock t = exact();
  const ObliqueShock s = oblique_shock_weak(2.0, 15.0, 1.4);
  EXPECT_NEAR(s.beta_deg, t.beta_deg, 1e-4);
  EXPECT_NEAR(s.mach2, t.mach2, 1e-5);
  EXPECT_NEAR(s.p2_p1, t.p2_p1, 1e-5);
  EXPECT_NEAR(t.beta_deg, 45.34, 0.005);  // the figures
}

// Runs the three frames on `cells` and checks them. `agreement` is the largest allowed difference of the
// relative Mach number between any two frames in any cell.
void check_three_frames(std::array<int, 3> cells, const std::string& grid, double agreement) {
  const ObliqueShock ex = exact();
  std::vector<FrameRun> runs;
  for (int f = 1; f <= 3; ++f) {
    const coupling::FlowConfig cfg = load_deck(fmt::format("frame{}.toml", f), cells);
    const std::string tag = fmt::format("{}_frame{}", grid, f);
    runs.push_back(run_case(cfg, tag, ShockField::mach_relative));
    const FrameRun& r = runs.back();
    print(tag, r, ex);
    EXPECT_NEAR(r.mach_relative, ex.mach1, 1e-12)
        << tag << ": the deck's air and mesh Mach do not make Mach 2";
    // The checks: converged 4 orders or more; 0.5 deg and 1 % are several times the spread of a
    // shock smeared over 3-4 cells (on the CI grid a cell is 0.02 wide: a cell at y = 0.5 is ~1.2 deg).
    EXPECT_GE(r.orders, 4.0) << tag;
    EXPECT_NEAR(r.m.beta_lsq, ex.beta_deg, 0.5) << tag;
    EXPECT_NEAR(r.m.beta_two_line, ex.beta_deg, 0.5) << tag;
    EXPECT_NEAR(r.m.mach2 / ex.mach2, 1.0, 0.01) << tag;
    EXPECT_NEAR(r.m.p2_p1 / ex.p2_p1, 1.0, 0.01) << tag;
  }
  const double gamma = 1.4;  // the decks' (default) ratio of specific heats
  // For make verify's report (scripts/verify-report collects report*.md from the build folders).
  std::ofstream rep(fmt::format("report_ramp_{}.md", grid));
  rep << fmt::format("## Compression ramp, three frames, {} x {} x {} cells\n\n", cells[0], cells[1],
                     cells[2]);
  rep << fmt::format(
      "Exact: beta {:.4f} deg, M2 {:.5f}, p2/p1 {:.5f}. Shock from the relative-Mach field.\n\n", ex.beta_deg,
      ex.mach2, ex.p2_p1);
  rep << "| frame (mesh, air Mach) | steps | orders | 4 orders at step (wall s, CPU s) | wall (s) | CPU (s) "
         "| "
         "beta 2 lines | beta LSQ | M2 | p2/p1 |\n|---|---|---|---|---|---|---|---|---|---|\n";
  const char* frames[] = {"(0, 2.0)", "(0.5, 1.5)", "(1.5, 0.5)"};
  for (int f = 0; f < 3; ++f) {
    const FrameRun& r = runs[std::size_t(f)];
    rep << fmt::format(
        "| {} | {} | {:.2f} | {} ({:.1f}, {:.1f}) | {:.1f} | {:.1f} | {:.3f} | {:.3f} | {:.4f} ({:+.2f} %) | "
        "{:.4f} ({:+.2f} %) |\n",
        frames[f], r.result.steps, r.orders, r.steps_to_4_orders, r.seconds_to_4_orders,
        r.cpu_seconds_to_4_orders, r.result.wall_seconds, r.cpu_seconds, r.m.beta_two_line, r.m.beta_lsq,
        r.m.mach2, 100.0 * (r.m.mach2 / ex.mach2 - 1.0), r.m.p2_p1, 100.0 * (r.m.p2_p1 / ex.p2_p1 - 1.0));
  }
  double worst = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const double d =
          max_mach_relative_difference(runs[a].result.blocks.at(0), runs[b].result.blocks.at(0), gamma);
      fmt::print("{}: max |M_rel frame {} - frame {}| = {:.3e}\n", grid, a + 1, b + 1, d);
      worst = std::max(worst, d);
    }
  rep << fmt::format(
      "\nLargest difference of the relative Mach number between two frames, any cell: {:.3e} "
      "(allowed {:.0e}).\n",
      worst, agreement);
  EXPECT_LE(worst, agreement);
}

// CI grid: 99 x 25 x 2 cells (two span cells, so that k-faces between cells are exercised). Converged to
// round-off (12 orders; the floor is 4e-14 ... 8e-14 of the first residual), the frames differ by ~1e-12.
TEST(RampCi, ThreeFramesOneSolution) { check_three_frames({99, 25, 2}, "ci", 1e-8); }

// The thesis grid, 199 x 50 x 11 (make verify).
TEST(RampFull, ThreeFramesOneSolution) { check_three_frames({199, 50, 11}, "full", 1e-8); }

// The OpenFOAM peer's grid and measurement (pressure crossings; peer.toml). Prints one line for
// scripts/compare-peer and checks the accuracy goal of issue 3: beta within 0.1 deg, M2 and p2/p1 within
// 0.3 % (the speed goal is the script's: it times both codes in the same session).
TEST(RampPeer, SameGridSameMeasurement) {
  const ObliqueShock ex = exact();
  const coupling::FlowConfig cfg = load_deck("peer.toml");
  const FrameRun r = run_case(cfg, "peer", ShockField::pressure);
  print("peer", r, ex);
  fmt::print(
      "PEER_RESULT wall_s={:.3f} steps={} orders={:.2f} beta_two_line={:.4f} beta_lsq={:.4f} mach2={:.5f} "
      "p2_p1={:.5f} us_per_cell_iteration={:.3f}\n",
      r.result.wall_seconds, r.result.steps, r.orders, r.m.beta_two_line, r.m.beta_lsq, r.m.mach2, r.m.p2_p1,
      r.result.us_per_cell_iteration);
  EXPECT_NEAR(r.m.beta_two_line, ex.beta_deg, 0.1);
  EXPECT_NEAR(r.m.beta_lsq, ex.beta_deg, 0.1);
  EXPECT_NEAR(r.m.mach2 / ex.mach2, 1.0, 0.003);
  EXPECT_NEAR(r.m.p2_p1 / ex.p2_p1, 1.0, 0.003);
}

}  // namespace
}  // namespace freeflight::verification
