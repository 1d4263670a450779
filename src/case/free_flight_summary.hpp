#pragma once
// What `freeflight check` and the start of a run say about a free flight's motion (the flow part has
// coupling's summary): the mode and frame, the atmosphere and gravity, the free stream, each store with its
// mass, CG, carriage attitude, release, components and their grids, the captive phase, the outputs.

#include <string>

#include "coupling/free_flight.hpp"

namespace freeflight::deck {

std::string describe_free_flight(const coupling::FreeFlightConfig& cfg);

}  // namespace freeflight::deck
