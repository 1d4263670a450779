#pragma once
// Output assembly of a flow run (thesis §3.1.2): Q is never changed; the writers take the derived fields
// of flow/output_fields.hpp (density, pressure, the inertial velocity, the velocity relative to the
// background grid V - V_C, the Mach number and total energy from it) and write VTK (.vtm + .vts), Plot3D
// q files of the relative ("visualisation corrected") variables, line probes and the wall-surface table.
//
// `frame_velocity` of every writer: V_C as each of this rank's blocks (FlowBlockSet::local, in that
// order) takes it, the velocity its relative fields are taken against. With frame C every block has the
// same; a deck without one gives each block its [block.motion] velocity (legacy_frame_velocities).

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <span>

#include "core/ghosted_array.hpp"
#include "coupling/flow_block_set.hpp"
#include "coupling/run_context.hpp"
#include "flow/flow_block.hpp"
#include "flow/output_fields.hpp"

namespace freeflight::coupling {

// The frame velocity of today's decks, which have no frame C: each block's [block.motion] translation
// velocity (a rotating block's: that of its axis point), one per block of set.local. Every deck block
// that moves translates with the same velocity or only rotates, so this is the V_C of its frame.
std::vector<Vec3> legacy_frame_velocities(const FlowBlockSet& set);

// The writers below are collective: every rank calls them with its part of the run's blocks. Each names
// every file it is about to create to `record` (RunContext::record_output) first.

// <dir>/<stem>_<step>.vtm and <dir>/<stem>_<step>/<stem>_<step>_<b>.vts per block b (0-based). Each rank
// writes the .vts of the blocks it owns (no field leaves its rank; the folder is shared), rank 0 the .vtm
// listing every block. Returns the .vtm path.
std::filesystem::path write_flow_vtk(const std::filesystem::path& dir, const std::string& stem, long step,
                                     const FlowBlockSet& set, double gamma,
                                     std::span<const Vec3> frame_velocity, double time,
                                     const OutputRecorder& record);

// The free stream as seen from the background grid: V_inf - V_C, its Mach number (a_inf = 1) and angle of
// attack in degrees, the same angle convention as flow/gas.hpp (alpha = atan2(v, u)). Plot3D readers take
// the q header's Mach as the reference of Cp = (p - p_inf) / (rho_inf M^2 / 2) (VTK's
// vtkMultiBlockPLOT3DReader does), and the q file holds momenta relative to the background grid, so the
// reference is the relative stream.
struct RelativeFreestream {
  Vec3 velocity;
  double mach = 0.0;
  double alpha_deg = 0.0;
};
RelativeFreestream relative_freestream(const Vec3& freestream_velocity, const Vec3& frame_velocity);

// <dir>/<stem>_<step>.q (relative variables at cell centres) and the cell centres as a Plot3D grid:
// <dir>/<stem>_cells.xyz when no grid moves (every block at its reference pose, not turning), else
// <dir>/<stem>_<step>_cells.xyz for each snapshot, so every q file keeps the geometry it was computed on.
// Multi-grid, binary, Fortran records (io/fortran_records.hpp), little endian, double precision. Each block's
// q header holds (Mach relative to the background grid, alpha relative to it in degrees, 0, time)
// (relative_freestream). One file holds every block: rank 0 writes it, each block's data coming from its
// owner in block order. `with_iblank` (an overset case): the grid file carries each cell's iblank (the
// centres are its vertices); without it the files are those of a case that never blanks. Returns the grid
// file written.
std::filesystem::path write_flow_plot3d(const std::filesystem::path& dir, const std::string& stem, long step,
                                        const FlowBlockSet& set, double gamma,
                                        const Vec3& freestream_velocity, std::span<const Vec3> frame_velocity,
                                        double time, const OutputRecorder& record, bool with_iblank = false);

// A line probe: `count` points from start to end, each value trilinearly interpolated from the cell
// centres around the point (grid/cell_locator.hpp: the dual cell of centroids, with the first ghost
// layer near a boundary) of the lowest-numbered block whose cells (vertex hexahedra) contain the point,
// whichever rank owns that block. A point outside every block (below a wall, beyond the far field) or in
// a hole cell is not found. Rank 0 writes a CSV of x, y, z, found (1 / 0) and every output variable
// (NaN when not found).
void write_probe(const std::filesystem::path& file, const Vec3& start, const Vec3& end, int count,
                 const FlowBlockSet& set, double gamma, std::span<const Vec3> frame_velocity);

// The value of every output variable at point x from the first of `blocks` whose interior cells contain
// it (not a hole): its index, or -1 when none does.
int sample_point(const Vec3& x, const std::vector<flow::FlowBlock>& blocks,
                 const std::vector<GhostedArray<double>>& fields,
                 std::array<double, flow::out_count>& values);

// The wall-surface table: one row per face of every tangent-wall region of every block, in block and
// region order: block (1-based), i, j, k (1-based index of the wall face's interior cell), x, y, z (face
// centroid), nx, ny, nz (unit normal into the fluid), area, then density, pressure, cp and mach_relative
// on the face (flow/wall_faces.hpp: the average of the interior cell and its ghost, i.e. the value the
// wall condition imposes and the loads integrate), with cp = (p - 1/gamma) / (|V_inf - V_C|^2 / 2) against
// the relative free stream |V_inf - V_C|. Rank 0 writes the CSV; returns false (writing nothing) when the
// case has no tangent wall.
bool write_wall_surface(const std::filesystem::path& file, const FlowBlockSet& set, double gamma,
                        const Vec3& freestream_velocity, std::span<const Vec3> frame_velocity);
const std::vector<std::string>& wall_surface_columns();

}  // namespace freeflight::coupling
