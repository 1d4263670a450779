#pragma once
// Prescribed rigid motion of a block (DESIGN.md "The pinned mode, precisely"; thesis §3.1.1):
//  - translation: a uniform grid speed V applied WITHOUT moving the vertices (the pinned-mode mechanism:
//    Beggar's redesigned metrics routine that just accepts the store velocity as grid speed);
//  - rotation: rate omega (a vector: rate times unit axis) about an axis through `point`, which moves the
//    vertices and the metrics each step; it may be combined with the translation velocity.
//
// Discrete geometric conservation: the grid flux of a face is g = integral of x_t . n dA, evaluated
// exactly for the bilinear face,
//   g = V . S + omega . M - (omega x point) . S,   S = integral n dA,  M = integral x x n dA,
// with M integrated by 2x2 Gauss points (exact: the integrand is bi-quadratic in the face parameters).
// Over the closed surface of a cell sum S = 0 and sum M = 0 identically, so the grid fluxes of a cell sum
// to zero to round-off (its volume is constant) and a uniform stream stays uniform.

#include "core/ghosted_array.hpp"
#include "core/mat3.hpp"
#include "core/rigid_transform.hpp"
#include "core/vec3.hpp"
#include "grid/metrics.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::flow {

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

// Sets the vertices of `block` to the rotated `vertices0` at time t (ghosts too) when the motion rotates,
// then recomputes `metrics`, the face grid fluxes `gflux` (1 comp per face layout) and the cell grid
// velocities `xt_cell` (3 comps).
void update_grid_motion(const GridMotion& motion, double t, const GhostedArray<double>& vertices0,
                        grid::StructuredBlock& block, grid::BlockMetrics& metrics,
                        std::array<GhostedArray<double>, 3>& gflux, GhostedArray<double>& xt_cell);

}  // namespace freeflight::flow
