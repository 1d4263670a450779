#pragma once
// Hole cutting by solid bodies (step 2 of assembly.hpp): each superblock's closed body surface (its wall
// patches triangulated, the deck's closing surfaces welded to them and oriented alike, what remains
// open capped) and the cells of other superblocks whose centres lie inside or on it.

#include <optional>
#include <span>
#include <vector>

#include "core/ghosted_array.hpp"
#include "core/rigid_transform.hpp"
#include "overset/assembly.hpp"
#include "overset/solid_body.hpp"

namespace freeflight::overset {

// Where the grids are in C for one assembly: poses, their inverses and the bounding boxes in C.
struct Placement {
  std::vector<RigidTransform> pose, to_ref;  // per grid: reference -> C, C -> reference
  std::vector<Box3> grid_box, sb_box;        // per grid, per superblock
};

// The closed body of every superblock (nullopt: no walls and no closing surface, or walls that enclose
// the flow rather than a solid: a domain's floor, a duct). `members`: the grids
// of each superblock. Throws std::invalid_argument naming the superblock's first grid when the surface
// cannot be closed.
std::vector<std::optional<SolidBody>> superblock_bodies(std::span<const OversetGrid> grids,
                                                        const std::vector<std::vector<int>>& members,
                                                        std::span<const ClosingSurface> closing,
                                                        const AssemblyOptions& options);

// What cut_holes keeps between assemblies: for grid g and a superblock s at bit for bit the same pose (one
// rigid body's grids), which of g's cells lie inside or on s's body, classified in their shared reference
// frame with the reference centres (no pose enters), for as long as the two keep the same pose.
struct HoleCutMemory {
  std::vector<std::vector<char>> inside;  // [g * superblocks + s]: per flat cell of g; empty: not kept
};

// Sets marks[g] to `hole` at the interior cells of grid g whose centres lie inside or on the body of
// another superblock.
void cut_holes(std::span<const OversetGrid> grids, const std::vector<std::vector<int>>& members,
               const std::vector<std::optional<SolidBody>>& bodies, const Placement& at,
               std::vector<GhostedArray<int>>& marks, int hole, HoleCutMemory& memory);

}  // namespace freeflight::overset
