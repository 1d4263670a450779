#pragma once
// Rigid motion of a block's grid, driven by a pose and a screw velocity (DESIGN.md "The pinned mode,
// precisely"; thesis §3.1.1): the vertices are pose.apply(reference vertices) and the grid speed of the
// point at C position x is  x_t = velocity + omega x (x - pose.t). A pure translation of the frame
// (pinned mode) is a uniform grid speed with the vertices left where they are (identity pose).
//
// Discrete geometric conservation: the grid flux of a face is g = integral of x_t . n dA, evaluated
// exactly for the bilinear face,
//   g = velocity . S + omega . M - (omega x pose.t) . S,   S = integral n dA,  M = integral x x n dA,
// with M integrated by 2x2 Gauss points (exact: the integrand is bi-quadratic in the face parameters).
// Over the closed surface of a cell sum S = 0 and sum M = 0 identically, so the grid fluxes of a cell sum
// to zero to round-off for any pose, velocity and omega (its volume is constant) and a uniform stream
// stays uniform.

#include <array>

#include "core/ghosted_array.hpp"
#include "core/mat3.hpp"
#include "core/rigid_transform.hpp"
#include "core/vec3.hpp"
#include "grid/metrics.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::flow {

// The legacy closed-form recipe of a deck's [block.motion] (until the integrator replaces it by pose
// sources): pose_of turns it into the GridPose of a time, and only GridPose moves grids.
struct GridMotion {
  Vec3 velocity{};  // uniform translation velocity (grid speed), non-dimensional
  Vec3 omega{};     // rotation rate vector, radians per non-dimensional time
  Vec3 point{};     // a point on the rotation axis (at t = 0; it translates with `velocity` only
                    // as a grid speed, the vertices stay in the computational frame)
  bool rotates() const { return omega.x != 0.0 || omega.y != 0.0 || omega.z != 0.0; }
};

// The pose of a block's grid in the computational frame C and its screw velocity, as coupling computes
// it each step (DESIGN.md "The pinned mode, precisely"): the vertices are pose.apply(reference vertices);
// the grid speed of the point at C position x is  x_t = velocity + omega x (x - pose.t), with `velocity`
// the INERTIAL velocity of the grid's reference origin (it includes V_C: the velocity within C plus the
// frame's own), omega the angular velocity. A background block fixed in C has pose = identity,
// velocity = V_C, omega = 0.
struct GridPose {
  RigidTransform pose;
  Vec3 velocity{};
  Vec3 omega{};
  Vec3 velocity_at(const Vec3& x) const { return velocity + cross(omega, x - pose.t); }
};

// Rotation by angle |omega| t about omega (Rodrigues).
Mat3 rotation_matrix(const Vec3& omega, double t);

// M = integral over the bilinear face (v0, v1, v2, v3 in cyclic order, normal (v1-v0) x (v3-v0) side)
// of x x n dA.
Vec3 face_moment(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& v3);

// The legacy recipe at time t as a pose: rotation by |omega| t about the axis through motion.point
// (the point stays put; the translation is a grid speed only, the vertices stay in C), with velocity
// chosen so that velocity_at(x) = motion.velocity + omega x (x - motion.point) for every x. At t = 0 and
// for a block that does not rotate the pose is the identity exactly.
GridPose pose_of(const GridMotion& motion, double t);

// vertices = pose.apply(vertices0) at every vertex, ghosts included (same layouts).
void place_vertices(const RigidTransform& pose, const GhostedArray<double>& vertices0,
                    GhostedArray<double>& vertices);

// The reference geometry a block's metrics and grid fluxes move rigidly from (block_pose.hpp): the metrics
// at the identity pose and the face moments M0 = face_moment of every reference face (ghost faces too;
// layouts of metrics.face_area, 3 comps). A rigid motion x = R x0 + t makes a face's moment
// M = R M0 + t x S, so the grid flux above is
//   g = velocity . S + omega . (R M0) + (omega . (t x S) - (omega x t) . S)
//     = velocity . S + (R^T omega) . M0,
// the bracket being zero (a triple product), and the moments never need the moved vertices.
struct RigidReference {
  grid::BlockMetrics metrics;
  std::array<GhostedArray<double>, 3> face_moment;
};

// The reference of a block whose vertices `vertices0` are at the identity pose, with their `metrics0`.
RigidReference rigid_reference(const GhostedArray<double>& vertices0, const grid::BlockMetrics& metrics0);

// The face grid fluxes `gflux` (1 comp per face layout, ghost faces too) and the cell grid velocities
// `xt_cell` (3 comps, at the centroids, ghosts too) of the screw velocity of `p` on the block's current
// `metrics` (already at p.pose), with the face moments of `reference` (needed only when p.omega is not
// zero: std::invalid_argument without it then).
void compute_grid_speeds(const GridPose& p, const grid::BlockMetrics& metrics,
                         const RigidReference* reference, std::array<GhostedArray<double>, 3>& gflux,
                         GhostedArray<double>& xt_cell);

}  // namespace freeflight::flow
