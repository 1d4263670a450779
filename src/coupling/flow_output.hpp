#pragma once
// Output assembly of a flow run (thesis §3.1.2): Q is never changed; the writers compute, in temporaries,
// density, pressure, the inertial velocity, the velocity relative to the grid V - x_t, the Mach number
// from it and the total energy from it (thesis eq. 53-54), and write VTK (.vtm + .vts), Plot3D q files of
// the relative ("visualisation corrected") variables, and line probes.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/ghosted_array.hpp"
#include "coupling/flow_block_set.hpp"
#include "coupling/run_context.hpp"
#include "flow/flow_block.hpp"

namespace freeflight::coupling {

// Components of the output field array, in this order.
enum OutputVar : int {
  out_density = 0,
  out_pressure = 1,
  out_velocity = 2,           // 3 components, inertial
  out_velocity_relative = 5,  // 3 components, V - x_t
  out_mach_relative = 8,
  out_energy_relative = 9,  // p / (gamma - 1) + rho |V - x_t|^2 / 2  (thesis eq. 54)
  out_mach = 10,            // |V| / a, inertial
  out_count = 11
};
// Column names of the scalar components ("velocity_x", ...), out_count of them.
const std::vector<std::string>& output_names();

// Output fields of one block on its interior and one ghost layer (ghost primitives must be filled).
GhostedArray<double> output_fields(const flow::FlowBlock& fb, double gamma);

// The writers below are collective: every rank calls them with its part of the run's blocks. Each names
// every file it is about to create to `record` (RunContext::record_output) first.

// <dir>/<stem>_<step>.vtm and <dir>/<stem>_<step>/<stem>_<step>_<b>.vts per block b (0-based). Each rank
// writes the .vts of the blocks it owns (no field leaves its rank; the folder is shared), rank 0 the .vtm
// listing every block. Returns the .vtm path.
std::filesystem::path write_flow_vtk(const std::filesystem::path& dir, const std::string& stem, long step,
                                     const FlowBlockSet& set, double gamma, double time,
                                     const OutputRecorder& record);

// <dir>/<stem>_<step>.q (relative variables at cell centres) and <dir>/<stem>_cells.xyz (the cell
// centres, written once per call: the grid may rotate): multi-grid, binary, Fortran records, little
// endian, double precision. The q header holds (Mach relative to the first block's grid, alpha, 0, time).
// One file holds every block: rank 0 writes it, each block's data coming from its owner in block order.
void write_flow_plot3d(const std::filesystem::path& dir, const std::string& stem, long step,
                       const FlowBlockSet& set, double gamma, double mach, double alpha, double time,
                       const OutputRecorder& record);

// A line probe: `count` points from start to end, each value trilinearly interpolated from the cell
// centres around the point (the dual cell found by Newton inversion of its trilinear map) of the
// lowest-numbered block that contains it, whichever rank owns that block. Rank 0 writes a CSV of
// x, y, z, found (1 / 0) and every output variable.
void write_probe(const std::filesystem::path& file, const Vec3& start, const Vec3& end, int count,
                 const FlowBlockSet& set, double gamma);

// The value of every output variable at point x from the first of `blocks` that contains it: its index,
// or -1 when none does.
int sample_point(const Vec3& x, const std::vector<flow::FlowBlock>& blocks,
                 const std::vector<GhostedArray<double>>& fields, std::array<double, out_count>& values);

}  // namespace freeflight::coupling
