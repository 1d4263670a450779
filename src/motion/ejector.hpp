#pragma once
// Ejectors (issue 4 item 6): forces at points and along directions fixed in the store, from a table of force
// against stroke or against time since release, acting from release until the stroke reaches its length or
// the time its end. The carriage (rack) is at rest in the inertial frame, so the stroke is the distance the
// store's ejector point has moved along the ejector's inertial direction at release.

#include <limits>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "core/quat.hpp"
#include "motion/rigid_body.hpp"

namespace freeflight::motion {

enum class EjectorTable { force_vs_stroke, force_vs_time };
inline constexpr EnumName<EjectorTable> ejector_table_names[] = {{EjectorTable::force_vs_stroke, "stroke"},
                                                                 {EjectorTable::force_vs_time, "time"}};
constexpr std::span<const EnumName<EjectorTable>> enum_names(EjectorTable) { return ejector_table_names; }

struct Ejector {
  std::string name;
  Vec3 point;                // application point, main-body frame, m
  Vec3 direction{0, -1, 0};  // unit push direction on the store, main-body axes
  EjectorTable table = EjectorTable::force_vs_time;
  std::vector<double> abscissa;  // stroke [m] or time since release [s], strictly increasing
  std::vector<double> force;     // N, one per abscissa (linear in between; 0 outside the table)
  double stroke_length = std::numeric_limits<double>::infinity();  // m: ends when the stroke reaches it
  double end_time = std::numeric_limits<double>::infinity();       // s after release: ends then
};

// What an ejector remembers (checkpointed): where its point was at release and whether it has ended.
struct EjectorState {
  bool active = false;
  Vec3 point_at_release;      // inertial, m
  Vec3 direction_at_release;  // inertial, unit
};

// Table value at x: linear interpolation, zero outside [first, last].
double ejector_table_force(const Ejector& e, double x);

// Starts an ejector at release from the store's pose (body origin and CG geometry given by `cg_body`).
EjectorState start_ejector(const Ejector& e, const RigidBodyState& s, const Vec3& cg_body);
double ejector_stroke(const Ejector& e, const EjectorState& es, const RigidBodyState& s, const Vec3& cg_body);

// The ejector's load on the store (force inertial, moment about the CG inertial), or zero once ended.
// `time_since_release` in s.
Loads ejector_loads(const Ejector& e, const EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                    double time_since_release);
// Ends the ejector when its stroke or time is reached (called after each step).
void update_ejector(const Ejector& e, EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                    double time_since_release);

}  // namespace freeflight::motion
