#pragma once
// A generated store of a flow deck ([[store]], docs/case-reference.md "Generated stores"; issue 10): its
// description (grid/store_grids.hpp) and, optionally, the background box sized around it. The deck's
// blocks with source store name one block of it each.

#include <optional>
#include <vector>

#include "grid/cartesian_grids.hpp"
#include "grid/generated_block.hpp"
#include "grid/store_grids.hpp"

namespace freeflight::coupling {

// A generated background's uniform core and the sphere about the store's CG it was sized to hold (grid
// units): a translating run warns when the store's sphere leaves it, where the interface mesh's outer
// fringe starts taking donors from the stretched cells.
struct BackgroundCore {
  Vec3 lo, hi;
  double radius = 0.0;
};

struct StoreConfig {
  grid::StoreDescription description;  // lengths in grid units
  // The background around the store: kind, target cells, far field, fall distance; its centre (the CG in
  // C at t = 0) given by the deck, its interface radius and minimum spacing filled in from the store grids.
  std::optional<grid::BackgroundSizing> background;
  std::optional<BackgroundCore> background_core;  // set with the background's grid (the deck's reader)
};

// Every block of the store, in order: make_store_grids' blocks, then the background (if any), with indices
// first_index, first_index + 1, ... (grid units, not yet scaled to flow units).
std::vector<grid::GeneratedBlock> store_blocks(const StoreConfig& store, int first_index = 0);

// The background alone (none without store.background), sized around `grids` (make_store_grids of
// store.description): what store_blocks appends, named "<store>.background", index `index`; with the core
// and radius it was sized to.
struct SizedBackground {
  grid::GeneratedBlock block;
  BackgroundCore core;
};
std::optional<SizedBackground> store_background(const StoreConfig& store, const grid::StoreGrids& grids,
                                                int index);
// The first axis (0, 1, 2: x, y, z) on which the sphere of core.radius about `cg` reaches out of the core,
// or -1 while it is inside.
int axis_leaving_core(const BackgroundCore& core, const Vec3& cg);

}  // namespace freeflight::coupling
