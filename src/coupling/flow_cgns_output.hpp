#pragma once
// The flow run's CGNS solution file (docs/output-files.md "CGNS"): <dir>/<stem>_<step>.cgns with one
// structured zone per block (in block order), its vertices, a CellCenter FlowSolution of the same
// variables as the VTK output (flow/output_fields.hpp, CGNS names), the cell "Iblank" and the time
// (io/cgns_solution.hpp).

#include <filesystem>
#include <span>
#include <string>

#include "core/vec3.hpp"
#include "coupling/flow_block_set.hpp"
#include "coupling/run_context.hpp"

namespace freeflight::coupling {

// The CGNS names of the output variables: one per flow::OutputVar component, in that order ("Density",
// "Pressure", "VelocityX", ...).
const std::vector<std::string>& cgns_output_names();

// Collective: every rank calls it with its blocks. One file holds every block, so rank 0 writes it, each
// block's vertices, fields and iblank coming from its owner in block order (parallel/block_gather.hpp:
// rank 0 holds one remote block at a time). Rank 0 names the file to `record` before creating it.
// Zones are named by the blocks, or "block<n>" (1-based) where a name is unusable in CGNS (over 32
// characters, a '/', or a name an earlier block has). The relative fields are taken against
// `frame_velocity`, one per block of set.local (coupling/flow_output.hpp). Returns the file's path.
std::filesystem::path write_flow_cgns(const std::filesystem::path& dir, const std::string& stem, long step,
                                      const FlowBlockSet& set, double gamma,
                                      std::span<const Vec3> frame_velocity, double time,
                                      const OutputRecorder& record);

}  // namespace freeflight::coupling
