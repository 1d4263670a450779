#pragma once
// Interfaces given in a deck (or a CGNS file) as two patches, with or without their transform: the
// transform found from, or checked against, the patches' vertices with the tolerance of automatic
// detection (grid/interface_detection.hpp).

#include <optional>
#include <span>

#include "core/index_box.hpp"
#include "core/vec3.hpp"
#include "grid/block_face.hpp"
#include "grid/block_interface.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

// Whether every face vertex of f's patch (f.cells + 1 along the face, on f.side) maps under f.to_donor to
// a face vertex of the donor on donor_side(f) lying at the same place less f.translation (receiver =
// donor + translation), within the coincidence tolerance at both vertices. Blocks are named by position.
bool patch_vertices_match(std::span<const StructuredBlock> blocks, const BlockInterface& f,
                          double relative_tolerance);

// The receiver entry of patch a (block_a's face side_a over cells_a, na cells) joined to patch b under the
// orientation t (its offset ignored: the one that lays a's patch on b's), without looking at vertices;
// nullopt when t cannot (not proper, a's face direction not onto b's, the senses not "out of a, into b",
// or the patch sizes differ under it).
std::optional<BlockInterface> oriented_patch(const std::array<int, 3>& na, Side side_a,
                                             const IndexBox& cells_a, int block_a,
                                             const std::array<int, 3>& nb, Side side_b,
                                             const IndexBox& cells_b, int block_b, IndexTransform t);

// The receiver entry of patch a (block_a's face side_a over cells_a, flow::BoundaryRegion convention)
// joined to patch b, with the proper transform that maps a's patch onto b's and under which their vertices
// match (patch_vertices_match); nullopt if there is none. Where several would (a patch with a symmetry
// and coincident vertices, e.g. next to an axis), the first in proper_orientations() order. The entry's
// cells are a's boundary layer under the patch; origin is left empty for the caller.
std::optional<BlockInterface> match_patches(std::span<const StructuredBlock> blocks, int block_a, Side side_a,
                                            const IndexBox& cells_a, int block_b, Side side_b,
                                            const IndexBox& cells_b, const Vec3& translation,
                                            double relative_tolerance);

}  // namespace freeflight::grid
