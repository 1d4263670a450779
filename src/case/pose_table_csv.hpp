#pragma once
// Reads a pose history of `[body.motion] kind = "table"` from a CSV file into a motion::PoseTable
// (docs/case-reference.md "Bodies and frame C"). Every error is an InputError
// "file:line: what was found, what was expected".
//
// A header naming the columns, then one row per instant, times strictly increasing:
//   time,x,y,z,qw,qx,qy,qz          attitude = "quaternion" (body -> grid axes, scalar first)
//   time,x,y,z,yaw,pitch,roll       attitude = "euler321" (core/euler.hpp, about the grid axes)
// in any column order. x, y, z: the body frame's origin in the parent (grid) frame. A quaternion within
// 1e-3 of unit length is normalised (files print few digits); one further off is refused. Lines starting
// with '#' and blank lines are skipped; spaces around values are ignored.

#include <filesystem>

#include "core/enum_names.hpp"
#include "motion/pose_source.hpp"

namespace freeflight::deck {

enum class PoseAttitudeForm { quaternion, euler321 };
inline constexpr EnumName<PoseAttitudeForm> pose_attitude_form_names[] = {
    {PoseAttitudeForm::quaternion, "quaternion"}, {PoseAttitudeForm::euler321, "euler321"}};
constexpr std::span<const EnumName<PoseAttitudeForm>> enum_names(PoseAttitudeForm) {
  return pose_attitude_form_names;
}

// How the file's numbers read: each scale multiplies the file's value to give the flow's units.
struct PoseTableFormat {
  PoseAttitudeForm attitude = PoseAttitudeForm::quaternion;
  double angle_scale = 1.0;   // radians per file angle unit (euler321)
  double time_scale = 1.0;    // flow time units per file time unit
  double length_scale = 1.0;  // flow length units per file length unit
};

motion::PoseTable read_pose_table(const std::filesystem::path& csv, const PoseTableFormat& format);

}  // namespace freeflight::deck
