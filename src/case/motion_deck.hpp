#pragma once
// The motion tables that trajectory decks (case/trajectory_deck.hpp) and free-flight decks
// (case/free_flight_deck.hpp) share, read one way for both: a body's mass properties, its
// [[body.component]] (hinged components with their cycles or hinge laws), its carriage attitude,
// velocity and rates (G&C axes), [release] with its [[release.ejector]], [gravity] and [telemetry]. Values
// are SI; the decks differ only in how positions are written (metres in a trajectory deck, grid units in
// a free-flight deck), which the caller's PositionReader settles. Errors are InputErrors naming
// file:line:col and the key.

#include <functional>
#include <string_view>
#include <vector>

#include "case/deck_table.hpp"
#include "core/quat.hpp"
#include "coupling/telemetry_writer.hpp"
#include "motion/ejector.hpp"
#include "motion/gravity.hpp"
#include "motion/hinged_component.hpp"
#include "motion/mass_properties.hpp"

namespace freeflight::deck {

// A position [x, y, z] of table t at key, returned in metres.
using PositionReader = std::function<Vec3(const Table& t, std::string_view key)>;

// Getters that also refuse nan and inf, so that nothing non-finite reaches the motion.
double finite_quantity(const Table& t, std::string_view key, Dimension d);
double finite_quantity_or(const Table& t, std::string_view key, Dimension d, double fallback);
Vec3 finite_vec3(const Table& t, std::string_view key, Dimension d);
Vec3 finite_vec3_or(const Table& t, std::string_view key, Dimension d, const Vec3& fallback);

// mass, Ixx Iyy Izz (required), Ixy Ixz Iyz: positive mass, a positive definite tensor obeying the triangle
// inequality.
motion::MassProperties read_mass_properties(const Table& t);

// The [[body.component]] of `body`, each with a name no other has; cg and hinge_point through `position`.
std::vector<motion::HingedComponent> read_components(const Table& body, const PositionReader& position);

// The carriage state of a [body]/[[body]]: yaw, pitch, roll (the attitude of the body's G&C axes
// relative to the G&C inertial axes), velocity and rates in G&C axes; returned in the CFD axes
// (core/frames.hpp): attitude body -> I, velocity in I, omega in body axes.
struct CarriageState {
  Quat attitude;
  Vec3 velocity;  // m/s
  Vec3 omega;     // rad/s
};
CarriageState read_carriage_state(const Table& body);

// [release] (optional): its time (s, default 0) and its [[release.ejector]], points through `position`.
struct ReleaseSpec {
  double time = 0.0;
  std::vector<motion::Ejector> ejectors;
};
ReleaseSpec read_release(const Table& root, const PositionReader& position);

// [gravity] (optional; absent: constant g0).
motion::Gravity read_gravity(const Table& root);

// [telemetry] (optional): units "si" | "imperial" and every (steps between rows).
struct TelemetrySpec {
  coupling::TelemetryUnits units = coupling::TelemetryUnits::si;
  long every = 1;
};
TelemetrySpec read_telemetry(const Table& root);

}  // namespace freeflight::deck
