#pragma once
// The sections of a `[case] type = "flow"` deck (docs/case-reference.md, "Flow cases"): [freestream],
// [[block]] with its generator parameters, [[block.boundary]] and [block.motion], [[interface]],
// [connectivity] and [partition] (case/interface_deck.hpp), [numerics], [time] with [[time.schedule]],
// [output] with [[output.probe]]. The flow solver is non-dimensional (DESIGN.md
// "Units"): lengths are in grid units, speeds in free-stream speeds of sound, times in grid units per
// speed of sound; angles need their unit ("15 deg", a bare number is refused). Errors name file:line:col and
// the key.

#include <array>
#include <functional>
#include <string_view>

#include "case/deck_table.hpp"
#include "case/flow_units.hpp"
#include "core/index_box.hpp"
#include "coupling/flow_run.hpp"
#include "flow/boundary.hpp"

namespace freeflight::deck {

// How parse_flow_case reads a deck that is more than a flow deck.
struct FlowDeckOptions {
  // The flow part of a free-flight deck (case/free_flight_deck.hpp): it must be dimensional, [time]
  // integrator is "bdf2" (the default; any other is refused), and the bodies are free-flight bodies
  // (parse_frame_and_bodies, case/body_deck.hpp).
  bool free_flight = false;
  // Reads the deck's other tables, given the flow part and its units; called when every flow table is
  // read, before unknown keys are refused (so that the keys it reads count as known) and before the grid
  // checks.
  std::function<void(coupling::FlowConfig& cfg, const FlowUnits& units)> read_rest;
};

coupling::FlowConfig parse_flow_case(const Table& root, const FlowDeckOptions& options = {});

// A Beggar-style region "(i1,j1,k1) (i2,j2,k2)" of 1-based cell indices, '*' for the last index, on a
// block of `cells`. The face is the index direction whose two bounds are equal (1: low side, last: high
// side); `face` ("imin" ... "kmax", empty when not given) settles a line, an edge or a one-cell-thick
// block. Throws InputError through `t` naming `key`.
flow::BoundaryRegion parse_region(const Table& t, std::string_view key, std::string_view range,
                                  std::string_view face, std::array<int, 3> cells, flow::BcKind kind);

}  // namespace freeflight::deck
