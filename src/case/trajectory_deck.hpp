#pragma once
// The sections of a `[case] type = "trajectory"` deck (docs/case-reference.md, "Trajectory cases"): [body]
// with
// [[body.component]] and their [[body.component.cycle]], [release] with [[release.ejector]], [aero],
// [atmosphere], [gravity], [freestream], [trajectory], [telemetry]. Everything is converted to SI and
// validated here (the tables shared with free-flight decks by case/motion_deck.hpp); errors name
// file:line:col and the key.

#include "case/deck_table.hpp"
#include "coupling/trajectory_run.hpp"

namespace freeflight::deck {

coupling::TrajectoryConfig parse_trajectory_case(const Table& root);

}  // namespace freeflight::deck
