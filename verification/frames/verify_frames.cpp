// Pinned vs translating on one code path (issue 8, verification "frame independence of loads"): the
// flat plate of plate_frames.toml flies a pose history (an accelerating descent with a pitch) once in the
// translating mode (C = I, its vertices move through the frame) and once pinned ([frame] follow: its
// reference point stays where it was, the frame takes the translation as V_C, which changes every step).
// Both runs put every face at the same inertial velocity and the same orientation, so they solve the
// same discrete problem; they differ in the coordinates of the vertices (offset by X_C, up to 1.6 plate
// chords here) and in how the grid speed is split between V_C and the body's velocity in C. The load
// histories (frame C axes, body axes, moments about the moving reference point) must agree to round-off:
// 1e-9 of the largest load — the metrics of vertices offset by O(1) differ by ~1e-15 relative and the
// 30 implicit steps carry that along, far below any real difference (the plate without its motion
// changes the loads by O(1), checked too).
//
// The version with a separate background grid, where the far field and the overlap differ between the
// two modes, needs overset assembly (issue 9, whose verification runs that pair).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "case/case.hpp"
#include "coupling/flow_run.hpp"

namespace freeflight {
namespace {

namespace fs = std::filesystem;

coupling::FlowResult run(const coupling::FlowConfig& cfg, const std::string& name,
                         const fs::path& restart_from = {}) {
  coupling::RunContext ctx;
  ctx.output_dir = fs::temp_directory_path() / ("ff_verify_frames_" + name);
  if (restart_from.empty()) {
    fs::remove_all(ctx.output_dir);
    fs::create_directories(ctx.output_dir);
  }
  ctx.quiet = true;
  ctx.restart_from = restart_from;
  return coupling::run_flow(cfg, ctx);
}

double largest_load(const coupling::FlowResult& r) {
  double m = 0.0;
  for (const auto& step : r.body_loads)
    for (const flow::WallLoads& l : step) m = std::max({m, norm(l.force), norm(l.moment)});
  return m;
}

double largest_difference(const coupling::FlowResult& a, const coupling::FlowResult& b) {
  double d = 0.0;
  for (std::size_t s = 0; s < a.body_loads.size(); ++s)
    for (std::size_t k = 0; k < a.body_loads[s].size(); ++k)
      d = std::max({d, norm(a.body_loads[s][k].force - b.body_loads[s][k].force),
                    norm(a.body_loads[s][k].moment - b.body_loads[s][k].moment)});
  return d;
}

double largest_vertex_move(const coupling::FlowResult& r) {
  double m = 0.0;
  for (const flow::FlowBlock& fb : r.blocks)
    for_each_index(fb.grid.vertex_box(), [&](int i, int j, int k) {
      const Vec3 x0{fb.vertices0(i, j, k, 0), fb.vertices0(i, j, k, 1), fb.vertices0(i, j, k, 2)};
      m = std::max(m, norm(fb.grid.vertex(i, j, k) - x0));
    });
  return m;
}

TEST(PinnedTranslating, PlateLoadsAgreeToRoundOff) {
  const deck::Case c =
      deck::load_case(fs::path(FREEFLIGHT_SOURCE_DIR) / "verification/frames/plate_frames.toml");
  ASSERT_TRUE(c.flow);
  const coupling::FlowConfig& translating = *c.flow;
  coupling::FlowConfig pinned = translating;
  pinned.frame.follow_body = 0;
  coupling::FlowConfig fixed = translating;
  fixed.bodies[0].motion = motion::FixedPose{};

  const coupling::FlowResult t = run(translating, "translating");
  const coupling::FlowResult p = run(pinned, "pinned");
  const coupling::FlowResult f = run(fixed, "fixed");
  ASSERT_EQ(t.body_loads.size(), 30u);
  ASSERT_EQ(p.body_loads.size(), 30u);
  const double scale = largest_load(t), diff = largest_difference(t, p), motion = largest_difference(t, f);
  const double move_t = largest_vertex_move(t), move_p = largest_vertex_move(p);
  std::printf(
      "plate on a pose history, 30 steps: largest load %.4e; pinned - translating %.3e (%.2e of it); "
      "fixed plate - translating %.3e; largest vertex displacement: translating %.3f, pinned %.3f\n",
      scale, diff, diff / scale, motion, move_t, move_p);
  EXPECT_GT(move_t, 1.0);           // the translating run's vertices travel with the body...
  EXPECT_LT(move_p, 0.5 * move_t);  // ...the pinned run's only turn about the reference point
  EXPECT_GT(motion, 0.05 * scale);  // the motion matters to the loads
  EXPECT_LT(diff, 1e-9 * scale);    // and the two modes agree to round-off
}

// A pinned run stopped at step 15 and restarted goes on bit for bit: frame C and the body's pose come
// back from the checkpoint (FlowRunState::frame_offset, frame_velocity, bodies), not from a closed form.
TEST(PinnedTranslating, PinnedRestartContinuesBitForBit) {
  const deck::Case c =
      deck::load_case(fs::path(FREEFLIGHT_SOURCE_DIR) / "verification/frames/plate_frames.toml");
  ASSERT_TRUE(c.flow);
  coupling::FlowConfig pinned = *c.flow;
  pinned.frame.follow_body = 0;
  const coupling::FlowResult whole = run(pinned, "whole");
  coupling::FlowConfig half = pinned;
  half.time.steps = 15;
  const coupling::FlowResult first = run(half, "halves");
  const coupling::FlowResult second = run(pinned, "halves", first.checkpoint);
  ASSERT_EQ(second.body_loads.size(), 15u);
  for (std::size_t s = 0; s < 15; ++s) {
    EXPECT_EQ(second.body_loads[s][0].force, whole.body_loads[15 + s][0].force) << s;
    EXPECT_EQ(second.body_loads[s][0].moment, whole.body_loads[15 + s][0].moment) << s;
  }
  for (std::size_t b = 0; b < whole.blocks.size(); ++b)
    EXPECT_EQ(second.blocks[b].q.storage(), whole.blocks[b].q.storage()) << b;
  std::ifstream in(fs::temp_directory_path() / "ff_verify_frames_halves" / "loads_plate.csv");
  std::string line;
  int rows = -1;  // the header
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 30);
}

}  // namespace
}  // namespace freeflight
