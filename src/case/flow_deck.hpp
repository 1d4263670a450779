#pragma once
// The sections of a `[case] type = "flow"` deck (docs/case-reference.md, "Flow cases"): [freestream],
// [[block]] with its generator parameters, [[block.boundary]] and [block.motion], [[interface]],
// [connectivity] and [partition] (case/interface_deck.hpp), [numerics], [time] with [[time.schedule]],
// [output] with [[output.probe]]. The flow solver is non-dimensional (DESIGN.md
// "Units"): lengths are in grid units, speeds in free-stream speeds of sound, times in grid units per
// speed of sound; angles need their unit ("15 deg", a bare number is refused). Errors name file:line:col and
// the key.

#include <array>
#include <string_view>

#include "case/deck_table.hpp"
#include "core/index_box.hpp"
#include "coupling/flow_run.hpp"
#include "flow/boundary.hpp"

namespace freeflight::deck {

coupling::FlowConfig parse_flow_case(const Table& root);

// A Beggar-style region "(i1,j1,k1) (i2,j2,k2)" of 1-based cell indices, '*' for the last index, on a
// block of `cells`. The face is the index direction whose two bounds are equal (1: low side, last: high
// side); `face` ("imin" ... "kmax", empty when not given) settles a line, an edge or a one-cell-thick
// block. Throws InputError through `t` naming `key`.
flow::BoundaryRegion parse_region(const Table& t, std::string_view key, std::string_view range,
                                  std::string_view face, std::array<int, 3> cells, flow::BcKind kind);

}  // namespace freeflight::deck
