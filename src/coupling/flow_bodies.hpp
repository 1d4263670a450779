#pragma once
// The bodies and the computational frame C of a flow run (issue 8; DESIGN.md "The pinned mode,
// precisely"). A body is a set of deck blocks that move as one rigid body (a dynamic group, thesis
// §2.2.1) driven by a pose source, and the owner of the loads on its wall regions. Blocks in no body are
// fixed in C (the background). Frame C translates relative to the inertial frame I with X_C(t), V_C(t):
//  - translating mode: V_C = `velocity` (0 by default: C = I), X_C = V_C t; bodies' vertices move;
//  - pinned mode (`follow` = a body): V_C is that body's reference-point velocity in I, X_C its
//    displacement since t = 0, so the point stays where it was in C; the background holds still and gets
//    V_C as grid speed.
// A body's pose source gives its pose in I; its pose in C is translation(-X_C) * pose_in_I.
// Every value here is non-dimensional (case/ converted it, core/reference_scales.hpp).

#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "motion/pose_source.hpp"

namespace freeflight::coupling {

struct FrameConfig {
  Vec3 velocity{};       // V_C when no body is followed
  int follow_body = -1;  // pinned mode: V_C follows this body's reference point (index into bodies)
};

struct FlowBodyConfig {
  std::string name;
  std::vector<int> blocks;        // 0-based deck blocks moving with the body (each in at most one body)
  motion::PoseSource motion;      // its pose in I (FixedPose: held at the reference pose)
  Vec3 reference_point{};         // body coordinates: the moment point (the CG), followed in pinned mode
  double reference_area = 1.0;    // S_ref of the coefficients (thesis eq. 55-56)
  double reference_length = 1.0;  // L_ref of the moment coefficients
  std::string origin;             // "deck.toml:42" for messages
};

// How loads are reported (histories and summaries).
enum class LoadUnits { si, imperial };  // N, N m  |  lbf, ft lbf

}  // namespace freeflight::coupling
