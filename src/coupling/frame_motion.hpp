#pragma once
// Frame C and the bodies' poses at a time (DESIGN.md "The pinned mode, precisely"; coupling/flow_bodies.hpp):
// each body's pose source gives its kinematics in the inertial frame I; frame C translates with X_C(t),
// V_C(t) — constant V_C (translating mode; C = I when it is zero), or following a body's reference point
// (pinned mode); a body's pose in C is translation(-X_C) * (its pose in I). The grid speed of every face
// is its inertial velocity: a background block fixed in C moves at V_C, a body's grid point at
// v_I + omega x (x - origin).

#include <vector>

#include "coupling/flow_block_set.hpp"
#include "coupling/flow_bodies.hpp"
#include "flow/grid_motion.hpp"
#include "motion/pose_source.hpp"

namespace freeflight::coupling {

struct FrameState {
  double time = 0.0;
  Vec3 offset{};                                 // X_C: C's origin in I
  Vec3 velocity{};                               // V_C
  std::vector<motion::BodyKinematics> inertial;  // per body: pose in I, inertial velocity, omega
  std::vector<motion::BodyKinematics> in_c;      // per body: pose in C, velocity within C, omega

  // The reference point (moment point, CG) of body b in C.
  Vec3 reference_point(const std::vector<FlowBodyConfig>& bodies, std::size_t b) const {
    return in_c[b].pose.apply(bodies[b].reference_point);
  }
};

// Fills fs.in_c from fs.inertial, fs.offset and fs.velocity: a body's pose in C is translation(-X_C) times
// its pose in I, its velocity within C its inertial one less V_C.
void set_poses_in_c(FrameState& fs);

// The frame and every body at time t. Throws std::domain_error when a pose table does not cover t.
FrameState frame_state(const FrameConfig& frame, const std::vector<FlowBodyConfig>& bodies, double t);

// The body of each deck block (-1: fixed in C).
std::vector<int> body_of_blocks(const std::vector<FlowBodyConfig>& bodies, std::size_t deck_blocks);

// The grid pose of every piece this rank owns (set.local order): its deck block's body in C, or fixed in C
// (identity) with grid speed V_C.
std::vector<flow::GridPose> grid_poses(const FlowBlockSet& set, const std::vector<int>& block_body,
                                       const FrameState& fs);

}  // namespace freeflight::coupling
