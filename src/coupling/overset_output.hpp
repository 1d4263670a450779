#pragma once
// An overset assembly for inspection in ParaView (issue 9, `freeflight grid`; docs/output-files.md): every
// grid at its pose in C as a .vts with the assembly's cell data, a .vtm collecting them, and the orphans
// as a CSV table.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/rigid_transform.hpp"
#include "coupling/run_context.hpp"
#include "overset/assembly.hpp"
#include "overset/overset_grid.hpp"

namespace freeflight::coupling {

// Writes <folder>/<stem>.vtm, <folder>/<stem>/<stem>_<g>.vts per grid g (0-based) and
// <folder>/<stem>_orphans.csv (grid (0-based), i, j, k (1-based), x, y, z in C), naming each file to
// `record` before creating it. Cell data of each grid: "iblank" (Int32: 1 field, -1 receiver, 0 hole),
// "donor_grid" (the receiver's donor grid, -1 for a non-receiver or an orphan), "orphan" (1 / 0),
// "non_field_members" (receivers among the donor stencil's cells) and "fresh" (1: a hole at the previous
// assembly that is not one now). Returns the files written, the .vtm first. Throws RunError on a failed
// write.
std::vector<std::filesystem::path> write_assembly_vtk(
    const std::filesystem::path& folder, const std::string& stem, std::span<const overset::OversetGrid> grids,
    std::span<const RigidTransform> poses, const overset::Assembly& assembly,
    const OutputRecorder& record = [](const std::filesystem::path&) {});

}  // namespace freeflight::coupling
