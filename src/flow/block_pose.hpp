#pragma once
// A block moved to a pose with a screw velocity (grid_motion.hpp GridPose), the one path by which any grid
// moves: coupling's poses each step or Newton sub-iteration, and the legacy [block.motion] through pose_of.

#include "flow/flow_block.hpp"
#include "flow/grid_motion.hpp"

namespace freeflight::flow {

// Puts `fb` at `p` and remembers it in fb.pose:
//  - the vertices become p.pose.apply(vertices0) (ghost vertices too) and the metrics the reference
//    metrics moved (grid::place_metrics: S = R S0, volumes V0 bit for bit), only when p.pose differs from
//    fb.pose.pose (an unchanged transform leaves the geometry bit for bit); the first such move keeps the
//    reference (fb.reference, from the identity pose the block must then be at, else std::logic_error);
//  - the face grid fluxes and cell grid velocities are recomputed when the transform, the velocity or
//    omega differ from fb.pose (so a velocity-only block follows a changed V_C).
// Q and its time levels are untouched: a rigid motion keeps every cell volume, so the time levels stay
// valid and the discrete GCL holds (grid_motion.hpp).
void set_grid_pose(FlowBlock& fb, const GridPose& p);

}  // namespace freeflight::flow
