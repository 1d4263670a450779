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

// Exact impulse (issue 7): the force is piecewise linear in its table variable, with corners at the table's
// abscissae and jumps at the table's ends and at the ejector's end. The run therefore integrates in pieces
// within which the force is one linear segment: time tables are split at the known times (release +
// ejector_time_breaks), stroke tables at the times the stroke reaches each of ejector_stroke_levels
// (located inside the step by the run, coupling/trajectory_run.cpp). Within a piece the force is that
// segment's linear formula (its continuation by round-off past the segment's ends, never the next
// segment's value), so each piece is smooth and RK4 keeps its fourth order.

// Where a store's ejector is, for the telemetry.
enum class EjectorPhase { held = 0, pushing = 1, ended = 2 };

// What an ejector remembers: where its point was at release and whether it has ended (checkpointed), and
// the table segment in force for the current piece (not checkpointed: set at every piece's start).
struct EjectorState {
  bool active = false;
  Vec3 point_at_release;      // inertial, m
  Vec3 direction_at_release;  // inertial, unit
  int segment = -1;           // table interval [abscissa[s], abscissa[s+1]]; -1 below it, n - 1 above
};

// Table value at x: linear interpolation, zero outside [first, last].
double ejector_table_force(const Ejector& e, double x);

// The interval of the table holding x (abscissa[s] <= x < abscissa[s + 1]; -1 below the table, n - 1 at
// or above its last abscissa), and the force of segment s at x: the segment's line, 0 outside the table.
int ejector_segment(const Ejector& e, double x);
double ejector_segment_force(const Ejector& e, int segment, double x);

// Times since release where a time table's force has a corner or a jump: its abscissae and end_time
// (finite ones, sorted). A stroke table's only known time is its end_time.
std::vector<double> ejector_time_breaks(const Ejector& e);
// Strokes where the force has a corner or a jump: a stroke table's abscissae and stroke_length; for a
// time table its stroke_length only (finite ones, sorted).
std::vector<double> ejector_stroke_levels(const Ejector& e);

// The table variable (stroke, or time since release) and the segment in force for a piece starting at
// state s: stroke tables from the stroke there; time tables from `piece_mid_time` (time since release
// at the middle of the piece, which the run splits at every time break).
void begin_ejector_piece(const Ejector& e, EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                         double piece_mid_time);
// The push along the ejector's direction, N (0 once ended), at state s in the current segment.
double ejector_force(const Ejector& e, const EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                     double time_since_release);

// Starts an ejector at release from the store's pose (body origin and CG geometry given by `cg_body`).
EjectorState start_ejector(const Ejector& e, const RigidBodyState& s, const Vec3& cg_body);
double ejector_stroke(const Ejector& e, const EjectorState& es, const RigidBodyState& s, const Vec3& cg_body);

// The ejector's load on the store (force inertial, moment about the CG inertial), or zero once ended.
// `time_since_release` in s.
Loads ejector_loads(const Ejector& e, const EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                    double time_since_release);
// Ends the ejector when its stroke or time is reached, and sets the segment of the state reached (called
// after each piece).
void update_ejector(const Ejector& e, EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                    double time_since_release);

}  // namespace freeflight::motion
