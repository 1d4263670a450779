// Grids driven by a pose and a screw velocity given each step (issue 8 item 1): the discrete GCL holds for
// any pose history (a uniform stream stays uniform, one block and two, backward Euler and BDF2, poses
// changed between Newton sub-iterations too), a velocity-only block follows a changed velocity, and the
// legacy [block.motion] recipe through pose_of is today's motion.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/block_pose.hpp"
#include "flow/gas.hpp"
#include "flow/step_phases.hpp"
#include "flow/time_stepper.hpp"
#include "flow_test_grids.hpp"
#include "grid/generators.hpp"
#include "multiblock_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

// A smooth pose history with everything at once: the frame velocity V_C changes every step, the grid
// turns about an axis that itself turns (R = Ra(th1) Rb(th2)), about a point c(t) that moves. The grid
// point x0 goes to R (x0 - c0) + c(t); omega and the origin's velocity are the exact derivatives.
GridPose history(double t) {
  const Vec3 vc{0.3 + 0.2 * std::sin(2.0 * t), -0.1 * std::cos(1.7 * t), 0.05 * t};
  const Vec3 a = normalized(Vec3{1.0, 2.0, -1.5}), b = normalized(Vec3{-0.5, 0.3, 1.0});
  const double th1 = 0.4 * std::sin(1.3 * t) + 0.2 * t, dth1 = 0.52 * std::cos(1.3 * t) + 0.2;
  const double th2 = 0.3 * (1.0 - std::cos(0.9 * t)), dth2 = 0.27 * std::sin(0.9 * t);
  const Mat3 ra = rotation_matrix(a, th1);
  const Mat3 r = ra * rotation_matrix(b, th2);
  const Vec3 c0{0.4, 0.3, -0.2};
  const Vec3 c = c0 + Vec3{0.1 * t, 0.05 * std::sin(2.0 * t), -0.03 * t * t};
  const Vec3 dc{0.1, 0.1 * std::cos(2.0 * t), -0.06 * t};
  GridPose p;
  p.pose = {r, c - r * c0};
  p.omega = dth1 * a + dth2 * (ra * b);
  p.velocity = vc + dc + cross(p.omega, p.pose.t - c);
  return p;
}

// What a 6-DOF's next estimate of the step's pose might be: the same history a little off.
GridPose nudged(double t, int m) { return history(t + 0.01 * double(m + 1)); }

double max_abs_deviation(const std::vector<FlowBlock>& blocks, const Vec5& q_inf) {
  double dev = 0.0;
  for (const FlowBlock& fb : blocks)
    for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
      for (int c = 0; c < 5; ++c) dev = std::max(dev, std::abs(fb.q(i, j, k, c) - q_inf[c]));
    });
  return dev;
}

struct PoseRun {
  Integrator integ = Integrator::bdf2;
  int steps = 24;
  bool pose_per_sub_iteration = false;  // new poses between the Newton sub-iterations
};

// Steps `blocks` through the history (every block at the same pose) with 3 Newton sub-iterations.
double run_history(std::vector<FlowBlock>& blocks, BlockHalos& halos, const PoseRun& c) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.05, gam);
  Numerics num;
  num.flux.gamma = gam;
  StepControls ctl;
  ctl.dt = 0.1;
  ctl.newton = 3;
  ctl.inner = 4;
  StepState st;
  PhaseTimes times;
  std::vector<GridPose> poses(blocks.size());
  for (int s = 0; s < c.steps; ++s) {
    const double t_new = st.time + ctl.dt;
    poses.assign(blocks.size(), history(t_new));
    if (!c.pose_per_sub_iteration) {
      EXPECT_FALSE(advance_step(blocks, halos, num, c.integ, ctl, w_inf, st, times, poses).failed);
      continue;
    }
    const StepPlan step = begin_step(blocks, poses, c.integ, ctl, st, times);
    StepOutcome out;
    for (int m = 0; m < ctl.newton; ++m) {
      EXPECT_TRUE(newton_sub_iteration(blocks, halos, num, step, w_inf, m, out, times));
      if (m + 1 < ctl.newton) {
        poses.assign(blocks.size(), nudged(t_new, m));
        set_grid_poses(blocks, poses, times);
      }
    }
    end_step(step, st);
  }
  return max_abs_deviation(blocks, to_conserved(w_inf, gam));
}

std::vector<FlowBlock> one_curvilinear_block(const Vec5& w_inf) {
  const std::array<int, 3> n{7, 6, 5};
  std::vector<FlowBlock> blocks(1);
  blocks[0].grid = testing::perturbed_box(n);
  blocks[0].boundaries = testing::all_round(BcKind::farfield, n);
  initialise_block(blocks[0], w_inf, gam);
  return blocks;
}

// Round-off of O(1) fluxes over 24 steps: the worst of these runs is a few 1e-15; a grid flux that does
// not close (e.g. the moment term dropped, or S and M from different vertices) is ~1e-3 per step here and
// fails by nine orders.
constexpr double tol = 1e-12;

TEST(GridPoseFreeStream, OneCurvilinearBlockUnderAPoseHistoryBackwardEulerAndBdf2) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.05, gam);
  BlockHalos halos;  // one block, no interfaces
  for (const Integrator integ : {Integrator::backward_euler, Integrator::bdf2}) {
    std::vector<FlowBlock> blocks = one_curvilinear_block(w_inf);
    const double dev = run_history(blocks, halos, {integ, 24, false});
    std::printf("pose history, 1 block, %s: max |Q - Q_inf| %.1e\n",
                integ == Integrator::bdf2 ? "BDF2" : "backward Euler", dev);
    EXPECT_LT(dev, tol);
    // The grid really went somewhere: the block's pose is the history's last (t = 24 x 0.1, summed).
    EXPECT_LT(norm(blocks[0].pose.pose.t - history(2.4).pose.t), 1e-12);
    EXPECT_GT(norm(blocks[0].pose.pose.t), 0.3);
  }
}

TEST(GridPoseFreeStream, PosesChangedBetweenNewtonSubIterations) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.05, gam);
  BlockHalos halos;
  for (const Integrator integ : {Integrator::backward_euler, Integrator::bdf2}) {
    std::vector<FlowBlock> blocks = one_curvilinear_block(w_inf);
    EXPECT_LT(run_history(blocks, halos, {integ, 20, true}), tol);
    // The last sub-iteration's pose (t = 20 x 0.1, summed).
    EXPECT_LT(norm(blocks[0].pose.velocity - nudged(2.0, 1).velocity), 1e-12);
  }
}

TEST(GridPoseFreeStream, TwoBlocksWithATurnedPieceAtTheSamePose) {
  using testing::Piece;
  grid::WavyBoxParams wp;
  wp.cells = {10, 6, 5};
  wp.amplitude = 0.05;
  std::vector<Piece> p = {{{{0, 0, 0}, {6, 6, 5}}}, {{{6, 0, 0}, {10, 6, 5}}}};
  p[1].axis = {1, 0, 2};
  p[1].sign = {1, -1, 1};
  std::array<BcKind, 6> far;
  far.fill(BcKind::farfield);
  const testing::CutCase c = testing::cut(grid::make_wavy_box(wp), p, far);
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.05, gam);
  for (const Integrator integ : {Integrator::backward_euler, Integrator::bdf2}) {
    testing::LocalRun r = testing::set_up(c, testing::one_rank(c), w_inf, gam);
    ASSERT_EQ(r.blocks.size(), 2u);
    const double dev = run_history(r.blocks, r.halos, {integ, 20, integ == Integrator::bdf2});
    std::printf("pose history, 2 blocks, %s: max |Q - Q_inf| %.1e\n",
                integ == Integrator::bdf2 ? "BDF2" : "backward Euler", dev);
    EXPECT_LT(dev, tol);
  }
}

// Per cell the grid fluxes of its six faces sum to zero to round-off for any pose, even far from the
// origin and spinning fast: the discrete GCL itself, not only its effect on one flow.
TEST(GridPose, GridFluxesOfEveryCellCloseForAnyPose) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.0, 0.0, gam);
  std::vector<FlowBlock> blocks = one_curvilinear_block(w_inf);
  FlowBlock& fb = blocks[0];
  for (const double t : {0.3, 1.7, 5.0}) {
    GridPose p = history(t);
    p.pose.t += Vec3{20.0 * t, -3.0, 7.0};
    p.omega = 4.0 * p.omega;
    set_grid_pose(fb, p);
    double worst = 0.0, scale = 0.0;
    for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
      const double sum = fb.gflux[0](i + 1, j, k) - fb.gflux[0](i, j, k) + fb.gflux[1](i, j + 1, k) -
                         fb.gflux[1](i, j, k) + fb.gflux[2](i, j, k + 1) - fb.gflux[2](i, j, k);
      worst = std::max(worst, std::abs(sum));
      scale = std::max(scale, std::abs(fb.gflux[0](i, j, k)));
    });
    EXPECT_GT(scale, 0.01);
    EXPECT_LT(worst, 1e-14 * (1.0 + norm(p.pose.t)) * scale) << t;
    // And each face's flux is the screw velocity's: x_t at the face centroid . S, exact for a flat face,
    // off by the faces' warp here (~1e-4 of the largest flux); a grid speed about the wrong point (the
    // origin instead of pose.t, ~100 away) would be off by ~|omega| 100 |S| ~ 1.
    double off = 0.0, flux = 0.0;
    for (int d = 0; d < 3; ++d)
      for_each_index(fb.gflux[d].layout().interior(), [&](int i, int j, int k) {
        const Vec3 s = fb.metrics.area(d, i, j, k);
        off = std::max(off,
                       std::abs(fb.gflux[d](i, j, k) -
                                dot(p.velocity_at(grid::face_centroid(fb.grid.vertices(), d, i, j, k)), s)));
        flux = std::max(flux, std::abs(fb.gflux[d](i, j, k)));
      });
    std::printf("t = %g: cell closure %.1e, face flux vs centroid x_t . S %.1e (fluxes up to %.2g)\n", t,
                worst, off, flux);
    EXPECT_LT(off, 1e-2 * flux) << t;
  }
}

// Today (before poses) a block that only translates had its grid speeds computed once at set-up.
TEST(GridPose, AVelocityOnlyBlockFollowsAChangedVelocity) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.0, 0.0, gam);
  std::vector<FlowBlock> blocks = one_curvilinear_block(w_inf);
  FlowBlock& fb = blocks[0];
  auto expect_speed = [&](const Vec3& v) {
    for (int d = 0; d < 3; ++d)
      for_each_index(fb.gflux[d].layout().with_ghosts(), [&](int i, int j, int k) {
        ASSERT_EQ(fb.gflux[d](i, j, k), dot(v, fb.metrics.area(d, i, j, k)));
      });
    for_each_index(fb.grid_velocity.layout().with_ghosts(), [&](int i, int j, int k) {
      ASSERT_EQ(
          (Vec3{fb.grid_velocity(i, j, k, 0), fb.grid_velocity(i, j, k, 1), fb.grid_velocity(i, j, k, 2)}),
          v);
    });
    EXPECT_EQ(fb.grid.vertices().storage(), fb.vertices0.storage());  // an identity pose moves nothing
  };
  expect_speed({});
  StepControls ctl;
  ctl.dt = 0.1;
  StepState st;
  PhaseTimes times;
  // Through begin_step's poses (V_C of the pinned mode, changing each step)...
  for (const Vec3 v : {Vec3{-0.5, 0.1, 0.0}, Vec3{-0.6, 0.0, 0.2}}) {
    const GridPose p{RigidTransform::identity(), v, {}};
    (void)begin_step(blocks, std::span<const GridPose>(&p, 1), Integrator::backward_euler, ctl, st, times);
    expect_speed(v);
  }
  // ... and through the legacy motion, evaluated each step.
  fb.motion.velocity = {0.25, -0.125, 0.5};
  (void)begin_step(blocks, {}, Integrator::bdf2, ctl, st, times);
  expect_speed(fb.motion.velocity);
}

TEST(GridPose, BeginStepRefusesAPoseCountOtherThanOnePerBlock) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.0, 0.0, gam);
  std::vector<FlowBlock> blocks = one_curvilinear_block(w_inf);
  const std::vector<GridPose> two(2);
  StepState st;
  PhaseTimes times;
  EXPECT_THROW((void)begin_step(blocks, two, Integrator::bdf2, {}, st, times), std::invalid_argument);
  EXPECT_THROW(set_grid_poses(blocks, {}, times), std::invalid_argument);
}

// The motion path before poses (update_grid_motion), kept here as the reference for pose_of: the grid
// rotated about motion.point by rotation_matrix(omega, t), x_t = velocity + omega x (x - point).
void legacy_motion(const GridMotion& motion, double t, FlowBlock& fb) {
  const bool rot = motion.rotates();
  if (rot) {
    const Mat3 r = rotation_matrix(motion.omega, t);
    for_each_index(fb.grid.vertices().layout().with_ghosts(), [&](int i, int j, int k) {
      const Vec3 x0{fb.vertices0(i, j, k, 0), fb.vertices0(i, j, k, 1), fb.vertices0(i, j, k, 2)};
      const Vec3 v = r * (x0 - motion.point) + motion.point;
      for (int c = 0; c < 3; ++c) fb.grid.vertices()(i, j, k, c) = c == 0 ? v.x : c == 1 ? v.y : v.z;
    });
    grid::update_metrics(fb.grid, fb.metrics);
  }
  const Vec3 wxp = cross(motion.omega, motion.point);
  auto vtx = [&](int i, int j, int k) { return fb.grid.vertex(i, j, k); };
  for (int d = 0; d < 3; ++d) {
    const int a = (d + 1) % 3, b = (d + 2) % 3;
    for_each_index(fb.gflux[d].layout().with_ghosts(), [&](int i, int j, int k) {
      const std::array<int, 3> p{i, j, k};
      auto at = [&](int da, int db) {
        std::array<int, 3> q = p;
        q[a] += da;
        q[b] += db;
        return vtx(q[0], q[1], q[2]);
      };
      const Vec3 sv = fb.metrics.area(d, i, j, k);
      double flux = dot(motion.velocity, sv);
      if (rot) flux += dot(motion.omega, face_moment(at(0, 0), at(1, 0), at(1, 1), at(0, 1))) - dot(wxp, sv);
      fb.gflux[d](i, j, k) = flux;
    });
  }
  for_each_index(fb.grid_velocity.layout().with_ghosts(), [&](int i, int j, int k) {
    const Vec3 v = motion.velocity + cross(motion.omega, fb.metrics.centroid(i, j, k) - motion.point);
    for (int c = 0; c < 3; ++c) fb.grid_velocity(i, j, k, c) = c == 0 ? v.x : c == 1 ? v.y : v.z;
  });
}

// The largest |a - b| over two arrays.
double max_diff(const LargeVector<double>& a, const LargeVector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t m = 0; m < a.size() && m < b.size(); ++m) d = std::max(d, std::abs(a[m] - b[m]));
  return d;
}

struct Compared {
  double vertices, gflux, grid_velocity;
};
Compared compare_with_legacy(const GridMotion& motion, double t) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.0, 0.0, gam);
  std::vector<FlowBlock> now = one_curvilinear_block(w_inf), before = one_curvilinear_block(w_inf);
  now[0].motion = before[0].motion = motion;
  set_grid_pose(now[0], pose_of(motion, t));
  legacy_motion(motion, t, before[0]);
  Compared c{max_diff(now[0].grid.vertices().storage(), before[0].grid.vertices().storage()), 0.0,
             max_diff(now[0].grid_velocity.storage(), before[0].grid_velocity.storage())};
  for (int d = 0; d < 3; ++d)
    c.gflux = std::max(c.gflux, max_diff(now[0].gflux[d].storage(), before[0].gflux[d].storage()));
  return c;
}

TEST(GridPose, PoseOfTheLegacyMotionIsTheLegacyMotion) {
  GridMotion translating;
  translating.velocity = {-0.5, 0.2, 0.1};
  GridMotion about_origin = translating;
  about_origin.omega = 0.7 * normalized(Vec3{1.0, 2.0, -1.5});
  GridMotion about_point = about_origin;
  about_point.point = {0.4, 0.3, -0.2};
  for (const double t : {0.0, 0.35, 2.0}) {
    // Bit for bit where the arithmetic is the same: no rotation, and the vertices of a rotation about the
    // origin. The metrics of a rotated block are its reference metrics rotated (grid::place_metrics), not
    // recomputed from the rotated vertices, and its grid fluxes come from the reference face moments
    // (grid_motion.hpp RigidReference): a few ulps of grid fluxes of faces of area ~0.1 and of speeds ~1.
    const Compared still = compare_with_legacy(translating, t);
    EXPECT_EQ(still.vertices, 0.0) << t;
    EXPECT_EQ(still.gflux, 0.0) << t;
    EXPECT_EQ(still.grid_velocity, 0.0) << t;
    const Compared turned = compare_with_legacy(about_origin, t);
    EXPECT_EQ(turned.vertices, 0.0) << t;
    EXPECT_LT(turned.gflux, 1e-15) << t;
    EXPECT_LT(turned.grid_velocity, 2e-15) << t;
    // About another point the pose applies R x0 + (p - R p) instead of R (x0 - p) + p: a few ulps of
    // coordinates up to ~2 (ulp 4.4e-16), of grid fluxes of faces of area ~0.1 and of speeds ~1.
    const Compared c = compare_with_legacy(about_point, t);
    std::printf("pose_of vs legacy about a point, t = %g: vertices %.1e, gflux %.1e, x_t %.1e\n", t,
                c.vertices, c.gflux, c.grid_velocity);
    EXPECT_LT(c.vertices, 2e-15) << t;
    EXPECT_LT(c.gflux, 1e-15) << t;
    EXPECT_LT(c.grid_velocity, 2e-15) << t;
  }
  // pose_of keeps x_t: velocity_at(x) is the legacy motion.velocity + omega x (x - point).
  const GridPose p = pose_of(about_point, 1.3);
  const Vec3 x{0.9, -0.4, 2.0};
  EXPECT_LT(norm(p.velocity_at(x) - (about_point.velocity + cross(about_point.omega, x - about_point.point))),
            1e-15);
  EXPECT_EQ(pose_of(translating, 5.0).pose.R, Mat3::identity());
  EXPECT_EQ(pose_of(about_point, 0.0).pose.t, Vec3{});
}

// begin_step without poses is begin_step with each block's pose_of(motion, t_new): the same run, bit for bit.
TEST(GridPose, NoPosesIsTheLegacyMotionEvaluatedEachStep) {
  GridMotion m;
  m.omega = {0.1, 0.3, -0.2};
  m.point = {0.4, 0.5, 0.3};
  m.velocity = {0.2, 0.0, 0.1};
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.05, gam);
  auto run = [&](bool give_poses) {
    std::vector<FlowBlock> blocks(1);
    blocks[0].grid = testing::perturbed_box({6, 5, 4});
    blocks[0].boundaries = testing::all_round(BcKind::farfield, {6, 5, 4});
    blocks[0].boundaries[2].kind = BcKind::tangent_wall;  // a wall makes the flow non-uniform
    blocks[0].motion = m;
    initialise_block(blocks[0], w_inf, gam);
    Numerics num;
    num.flux.gamma = gam;
    StepControls ctl;
    ctl.dt = 0.1;
    ctl.newton = 2;
    ctl.inner = 3;
    StepState st;
    PhaseTimes times;
    BlockHalos halos;
    for (int s = 0; s < 4; ++s) {
      const GridPose p = pose_of(m, st.time + ctl.dt);
      std::span<const GridPose> poses;
      if (give_poses) poses = {&p, 1};
      EXPECT_FALSE(advance_step(blocks, halos, num, Integrator::bdf2, ctl, w_inf, st, times, poses).failed);
    }
    return blocks[0].q.storage();
  };
  EXPECT_EQ(run(false), run(true));
}

// The reference geometry is kept only by a block that turns (a block that holds still or translates, such
// as a background, keeps none), and only once: later poses move the metrics from it, so a block taken
// round and back to the identity has its reference metrics again bit for bit.
TEST(GridPose, OnlyATurningBlockKeepsItsReference) {
  const Vec5 w_inf = freestream_primitive(0.8, 0.0, 0.0, gam);
  std::vector<FlowBlock> blocks = one_curvilinear_block(w_inf);
  FlowBlock& fb = blocks[0];
  const grid::BlockMetrics start = fb.metrics;
  GridPose translating;
  translating.velocity = {0.3, -0.1, 0.0};
  set_grid_pose(fb, translating);
  EXPECT_FALSE(fb.reference);
  GridPose turned = translating;
  turned.pose = RigidTransform::rotation_about(rotation_matrix({0.2, 0.5, -0.4}, 1.0), {0.1, 0.2, 0.3});
  turned.omega = {0.2, 0.5, -0.4};
  set_grid_pose(fb, turned);
  ASSERT_TRUE(fb.reference);
  EXPECT_FALSE(fb.metrics.face_area[0].storage() == start.face_area[0].storage());
  set_grid_pose(fb, translating);
  for (int d = 0; d < 3; ++d) {
    EXPECT_TRUE(fb.metrics.face_area[d].storage() == start.face_area[d].storage()) << d;
  }
  EXPECT_TRUE(fb.metrics.volume.storage() == start.volume.storage());
  EXPECT_TRUE(fb.metrics.cell_centroid.storage() == start.cell_centroid.storage());
}

}  // namespace
}  // namespace freeflight::flow
