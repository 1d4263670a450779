#pragma once
// What a flow run will hold in memory, estimated before anything is allocated, so that a grid too large
// for the machine is refused at `check` (it used to end in std::bad_alloc after minutes).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace freeflight::deck {

// Bytes of the arrays of one flow::FlowBlock of `cells` (grid, metrics, states, fluxes, Jacobians), taken
// from the arrays of a real block (see the .cpp), plus the two time levels a checkpoint copies out.
// A block that turns (a store's, or a [block.motion] with a rotation) also keeps its reference geometry
// (flow::RigidReference): `turns`.
double flow_block_bytes(const std::array<int, 3>& cells, bool turns = false);

// Physical memory of this machine in bytes (sysconf), or nothing where it cannot be told.
std::optional<double> physical_memory_bytes();

// "GiB" figures for messages: 1.5 GiB, 820 MiB.
std::string human_bytes(double bytes);

}  // namespace freeflight::deck
