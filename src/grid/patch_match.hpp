#pragma once
// Matching one face patch of a block to one of another block (or of itself) vertex by vertex, for the
// interfaces a deck or a grid file names (the automatic search over all faces is
// grid/interface_detection.hpp). A patch is named as flow::BoundaryRegion names it: the receiver cells
// next to the face (the range along the side's own direction ignored).

#include <optional>
#include <vector>

#include "core/index_box.hpp"
#include "core/vec3.hpp"
#include "grid/block_face.hpp"
#include "grid/index_transform.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

struct FacePatch {
  Side side = Side::imin;
  IndexBox cells;
};

// The transform with the given axes and signs (a's direction d along b's axis[d], sign[d]) that takes
// patch a onto patch b, moving out of a into b; nullopt when the axes and signs cannot do that (a's face
// direction not onto b's, the senses not "out of a, into b", or the patch sizes differ).
std::optional<IndexTransform> patch_transform(const FacePatch& a, const std::array<int, 3>& a_cells,
                                              const FacePatch& b, const std::array<int, 3>& b_cells,
                                              const std::array<int, 3>& axis, const std::array<int, 3>& sign);

// The largest distance between a face vertex of patch a and its image vertex of block b under t (plus
// `translation`: a's position = b's + translation), divided by the smallest edge at the a vertex.
double patch_mismatch(const StructuredBlock& a, const FacePatch& pa, const StructuredBlock& b,
                      const IndexTransform& t, const Vec3& translation);

// Every proper orientation taking patch a onto patch b whose vertices coincide within `tolerance`
// (relative to the smallest edge at each vertex). More than one means a degenerate face.
std::vector<IndexTransform> matching_transforms(const StructuredBlock& a, const FacePatch& pa,
                                                const StructuredBlock& b, const FacePatch& pb,
                                                const Vec3& translation, double tolerance);

}  // namespace freeflight::grid
