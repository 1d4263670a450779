#pragma once
// A `[case] type = "free_flight"` deck (docs/case-reference.md, "Free-flight cases"; issue 11): a
// dimensional flow deck (case/flow_deck.hpp) whose [[body]] tables carry the motion (mass, inertia, cg,
// carriage attitude and release state, hinged [[body.component]] with their grids), plus [release] with its
// [[release.ejector]], [free_flight], [captive], [gravity] and [telemetry] (case/motion_deck.hpp), read into
// coupling::FreeFlightConfig: the motion in SI, metres in the inertial CFD frame (coupling/free_flight.hpp).
// Errors are InputErrors naming file:line:col and the key.

#include "case/deck_table.hpp"
#include "coupling/free_flight.hpp"

namespace freeflight::deck {

coupling::FreeFlightConfig parse_free_flight_case(const Table& root);

// The geometric altitude (m) whose US 1976 pressure is `pressure` (Pa): the release altitude of a free
// stream given by pressure and temperature. Throws std::domain_error outside the Standard's range.
double us1976_pressure_altitude(double pressure);

}  // namespace freeflight::deck
