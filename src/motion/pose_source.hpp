#pragma once
// Prescribed rigid-body poses (issue 8 item 2): one source of a body's pose and screw velocity as a
// function of time, whatever drives it — a constant translation and rotation, a pose history replayed
// from a table (a captive trajectory, a wind-tunnel sting motion), a sinusoidal pitch / plunge oscillation
// (forced-oscillation runs). The pose maps the body's reference (grid) coordinates into the parent frame:
// x_parent = pose.R x_body + pose.t (DESIGN.md "Transforms"). The velocity of any body point at parent
// position x is  velocity + omega x (x - pose.t): `velocity` is that of the body frame's origin, omega the
// angular velocity, both in parent axes. Time is in whatever unit the source was given in (the deck makes
// it the run's time unit).

#include <string>
#include <variant>
#include <vector>

#include "core/quat.hpp"
#include "core/rigid_transform.hpp"
#include "core/vec3.hpp"

namespace freeflight::motion {

struct BodyKinematics {
  RigidTransform pose;  // body -> parent
  Vec3 velocity{};      // of the body frame's origin (the parent point pose.t), parent axes
  Vec3 omega{};         // angular velocity, parent axes
  // Velocity of the body point now at parent position x.
  constexpr Vec3 velocity_at(const Vec3& x) const { return velocity + cross(omega, x - pose.t); }
};

// Held at its reference pose (identity) for ever.
struct FixedPose {};

// Translation at `velocity` and rotation at `omega` (rate times unit axis, constant) about the axis through
// `point`; the axis point translates with the body. pose(t) = translation(velocity t) * rotation by
// |omega| t about `point`.
struct ConstantRateMotion {
  Vec3 velocity{};
  Vec3 omega{};
  Vec3 point{};
};

// A pose history: at time[n] the body origin is at position[n] and its attitude is attitude[n] (body ->
// parent). Between rows: the position a C2 cubic spline (not-a-knot ends), the attitude a C1 spline of unit
// quaternions (cubic Hermite in the rotation-vector tangent space of each interval), so velocity and
// omega are continuous and are the exact derivatives of the interpolated pose. Outside [time.front(),
// time.back()] the pose is refused (std::domain_error): a run must not extrapolate a table silently.
struct PoseTable {
  std::vector<double> time;  // strictly increasing, at least 2 rows
  std::vector<Vec3> position;
  std::vector<Quat> attitude;  // unit; sign flips between rows are taken out (the shorter arc)
};

// Forced oscillation about the axis through `point` (body coordinates at the reference pose):
//   pitch angle  theta(t) = mean_angle + amplitude sin(frequency t + phase)   about `axis` (unit)
//   plunge       h(t) = plunge_amplitude sin(frequency t + plunge_phase)      along `plunge_direction`
// pose(t) = translation(h(t) plunge_direction) * rotation by theta(t) about `point`.
struct OscillationMotion {
  Vec3 point{};
  Vec3 axis{0.0, 0.0, 1.0};
  double mean_angle = 0.0;  // rad
  double amplitude = 0.0;   // rad
  double frequency = 0.0;   // rad per unit time (2 pi f)
  double phase = 0.0;       // rad
  Vec3 plunge_direction{0.0, 1.0, 0.0};
  double plunge_amplitude = 0.0;  // length
  double plunge_phase = 0.0;      // rad
};

using PoseSource = std::variant<FixedPose, ConstantRateMotion, PoseTable, OscillationMotion>;

// The kinematics at time t. Throws std::domain_error for a table outside its time range.
BodyKinematics evaluate(const PoseSource& source, double t);

// The time range a source can be evaluated over ([-inf, inf] except for a table).
struct TimeRange {
  double first, last;
};
TimeRange time_range(const PoseSource& source);

// Checks a table (sizes, at least 2 rows, strictly increasing finite times, finite positions, unit
// quaternions within 1e-6): an empty string when valid, else what is wrong, naming the 1-based row.
std::string check_pose_table(const PoseTable& table);

}  // namespace freeflight::motion
