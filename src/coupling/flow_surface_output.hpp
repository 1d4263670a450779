#pragma once
// The wall surface as VTK PolyData ParaView opens (issue 8 item 3): <dir>/<stem>_surface_<step>.vtp,
// one quad per face of every tangent-wall region of every piece (piece, region order, i fastest), its
// normal pointing into the fluid, with cell data on the face state of flow/wall_faces.hpp (the values
// the loads integrate):
//   pressure (p*), cp = (p - p_ref) / q_ref, mach_relative = |V - x_t| / a, body (BoundaryRegion::body;
//   -1 for a wall in no body's loads), block (0-based piece), normal (unit, into the fluid).

#include <filesystem>
#include <string>

#include "coupling/flow_block_set.hpp"
#include "coupling/run_context.hpp"

namespace freeflight::coupling {

// Collective: each piece's faces come to rank 0 in piece order (parallel/block_gather.hpp), rank 0
// writes the file, having named it to `record` first. p_ref is normally 1/gamma (the free-stream static
// pressure), q_ref the reference dynamic pressure M^2 / 2. Returns the path on rank 0 (an empty path
// elsewhere, and on rank 0 when the case has no tangent wall: then nothing is written).
std::filesystem::path write_flow_surface(const std::filesystem::path& dir, const std::string& stem, long step,
                                         const FlowBlockSet& set, double gamma, double p_ref, double q_ref,
                                         double time, const OutputRecorder& record);

}  // namespace freeflight::coupling
