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

// The free stream as seen from a block's grid: V_inf minus the grid's translation speed (the velocity of
// the rotation axis point), its Mach number (a_inf = 1) and angle of attack in degrees, the same angle
// convention as flow/gas.hpp (alpha = atan2(v, u)). Plot3D readers take the q header's Mach as the
// reference of Cp = (p - p_inf) / (rho_inf M^2 / 2) (VTK's vtkMultiBlockPLOT3DReader does), and the q
// file holds momenta relative to the grid, so the reference is the relative stream.
struct RelativeFreestream {
  Vec3 velocity;
  double mach = 0.0;
  double alpha_deg = 0.0;
};
RelativeFreestream relative_freestream(const Vec3& freestream_velocity, const flow::GridMotion& motion);

// <dir>/<stem>_<step>.q (relative variables at cell centres) and the cell centres as a Plot3D grid:
// <dir>/<stem>_cells.xyz when no block rotates, else <dir>/<stem>_<step>_cells.xyz for each snapshot, so
// every q file keeps the geometry it was computed on. Multi-grid, binary, Fortran records, little endian,
// double precision. Each block's q header holds (Mach relative to that block's grid, alpha relative to
// it in degrees, 0, time) (relative_freestream). One file holds every block: rank 0 writes it, each
// block's data coming from its owner in block order. Returns the grid file written.
std::filesystem::path write_flow_plot3d(const std::filesystem::path& dir, const std::string& stem, long step,
                                        const FlowBlockSet& set, double gamma,
                                        const Vec3& freestream_velocity, double time,
                                        const OutputRecorder& record);

// A line probe: `count` points from start to end, each value trilinearly interpolated from the cell
// centres around the point (grid/cell_locator.hpp: the dual cell of centroids, with the first ghost
// layer near a boundary) of the lowest-numbered block whose cells (vertex hexahedra) contain the point,
// whichever rank owns that block. A point outside every block (below a wall, beyond the far field) or in
// a hole cell is not found. Rank 0 writes a CSV of x, y, z, found (1 / 0) and every output variable
// (NaN when not found).
void write_probe(const std::filesystem::path& file, const Vec3& start, const Vec3& end, int count,
                 const FlowBlockSet& set, double gamma);

// The value of every output variable at point x from the first of `blocks` whose interior cells contain
// it (not a hole): its index, or -1 when none does.
int sample_point(const Vec3& x, const std::vector<flow::FlowBlock>& blocks,
                 const std::vector<GhostedArray<double>>& fields, std::array<double, out_count>& values);

// The wall-surface table: one row per face of every tangent-wall region of every block, in block and
// region order: block (1-based), i, j, k (1-based index of the wall face's interior cell), x, y, z (face
// centroid), nx, ny, nz (unit normal into the fluid), area, then density, pressure, cp and mach_relative
// on the face (flow/wall_faces.hpp: the average of the interior cell and its ghost, i.e. the value the
// wall condition imposes and the loads integrate), with cp = (p - 1/gamma) / (|V_rel|^2 / 2) against the
// block's relative free stream. Rank 0 writes the CSV; returns false (writing nothing) when the case has no
// tangent wall.
bool write_wall_surface(const std::filesystem::path& file, const FlowBlockSet& set, double gamma,
                        const Vec3& freestream_velocity);
const std::vector<std::string>& wall_surface_columns();

}  // namespace freeflight::coupling
