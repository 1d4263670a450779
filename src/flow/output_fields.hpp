#pragma once
// The derived fields of the flow output (thesis §3.1.2, eq. 53-54; DESIGN.md "Flow solver", "Output
// never changes Q itself"): from a block's primitives, in temporaries, density, pressure, the inertial
// velocity V and Mach number, and the velocity relative to the background grid V - V_C with the Mach
// number and total energy taken from it. V_C is the velocity of frame C (DESIGN.md "The pinned mode,
// precisely"), the same on every block, so the relative field is continuous across an overlap with a
// rotating store grid (a block's own grid speed x_t = V_C + omega x r would make it jump there).

#include <string>
#include <vector>

#include "core/ghosted_array.hpp"
#include "core/vec3.hpp"
#include "flow/flow_block.hpp"

namespace freeflight::flow {

// Components of the output field array, in this order.
enum OutputVar : int {
  out_density = 0,
  out_pressure = 1,
  out_velocity = 2,           // 3 components, inertial
  out_velocity_relative = 5,  // 3 components, V - V_C
  out_mach_relative = 8,      // |V - V_C| / a
  out_energy_relative = 9,    // p / (gamma - 1) + rho |V - V_C|^2 / 2  (thesis eq. 54)
  out_mach = 10,              // |V| / a, inertial
  out_count = 11
};
// Column names of the scalar components ("velocity_x", ...), out_count of them.
const std::vector<std::string>& output_names();

// Output fields of one block on its interior and one ghost layer (ghost primitives must be filled), the
// relative ones against `frame_velocity` (V_C).
GhostedArray<double> output_fields(const FlowBlock& fb, double gamma, const Vec3& frame_velocity);

}  // namespace freeflight::flow
