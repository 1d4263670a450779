#pragma once
// The bodies and frame C of a flow deck (docs/case-reference.md "Bodies and frame C";
// coupling/flow_bodies.hpp):
// [[body]] with its [body.motion] (a pose source: fixed, constant rates, a pose table, a forced
// oscillation), [frame] (V_C given, or following a body's reference point), and the `body` key of
// [[block.boundary]] (which body a wall region's loads count in). Every length, time, speed and rate is
// read through FlowUnits, so a dimensional deck's units apply. Errors are InputErrors naming file:line.

#include <string>
#include <vector>

#include "case/deck_table.hpp"
#include "case/flow_units.hpp"
#include "coupling/flow_run.hpp"

namespace freeflight::deck {

// Fills cfg.bodies, cfg.frame and every region's flow::BoundaryRegion::body (a body's tangent_wall
// regions by default, a region's own `body` key otherwise; -1 for the rest). Needs cfg.blocks (with
// their regions, the deck's [[block.boundary]] ones first, in order), cfg.freestream and cfg.time parsed
// already: a steady run refuses motion, a pose table must cover the run's time span. `block_names[i]` is
// the deck name of cfg.blocks[i].
// free_flight: the bodies of a free-flight deck (case/free_flight_deck.hpp), whose motion the 6-DOF
// computes: their pose sources stay FixedPose ([body.motion] is refused, and so are [frame], which the mode
// sets, and reference_point: the moment point is the body's `cg`, grid units, by default its generated
// store's CG); each [[body.component]] with `blocks` becomes a body of its own, "<body>.<component>" (its
// reference point its cg, its reference area and length by default the body's), after its body.
// Returns, per cfg.bodies entry, the 0-based [[body]] table it comes from (a component's body: its body's).
std::vector<int> parse_frame_and_bodies(const Table& root, const FlowUnits& units,
                                        const std::vector<std::string>& block_names,
                                        coupling::FlowConfig& cfg, bool free_flight = false);

// Whether a body's pose source or the frame moves some grid through the air (still air is then a valid
// free stream).
bool bodies_move(const coupling::FlowConfig& cfg);

// The time the run reaches after cfg.time.steps steps of its time step and schedule (flow units); 0 for a
// steady run. A restart reaches the same time: the steps and the schedule before its step are the deck's.
double run_end_time(const coupling::FlowTimeConfig& time);

}  // namespace freeflight::deck
