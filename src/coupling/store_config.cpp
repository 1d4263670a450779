#include "coupling/store_config.hpp"

namespace freeflight::coupling {

namespace {

// The deck's sizing with what the store grids decide filled in.
grid::BackgroundSizing filled_sizing(const StoreConfig& store, const grid::StoreGrids& grids) {
  grid::BackgroundSizing sizing = *store.background;
  // The background's core must hold the interface mesh (or, without one, the store grids) under any
  // rotation about the centre, and never be finer than the interface mesh.
  sizing.interface_radius = grids.interface_radius;
  if (sizing.interface_radius <= 0.0) {
    const Vec3 c = store.description.cg;
    for (const double x : {grids.lo.x, grids.hi.x})
      for (const double y : {grids.lo.y, grids.hi.y})
        for (const double z : {grids.lo.z, grids.hi.z})
          sizing.interface_radius = std::max(sizing.interface_radius, norm(Vec3{x, y, z} - c));
  }
  sizing.min_core_spacing = grids.interface_spacing;
  sizing.store_length = grid::body_length(store.description.body.profile);
  return sizing;
}

}  // namespace

std::optional<SizedBackground> store_background(const StoreConfig& store, const grid::StoreGrids& grids,
                                                int index) {
  if (!store.background) return std::nullopt;
  const grid::BackgroundSizing sizing = filled_sizing(store, grids);
  grid::BackgroundParams p = grid::size_background(sizing);
  p.name = store.description.name + ".background";
  p.index = index;
  return SizedBackground{grid::make_background(p),
                         BackgroundCore{p.core_lo, p.core_hi, sizing.interface_radius}};
}

int axis_leaving_core(const BackgroundCore& core, const Vec3& cg) {
  for (int d = 0; d < 3; ++d)
    if (cg[d] - core.radius < core.lo[d] || cg[d] + core.radius > core.hi[d]) return d;
  return -1;
}

std::vector<grid::GeneratedBlock> store_blocks(const StoreConfig& store, int first_index) {
  grid::StoreGrids grids = grid::make_store_grids(store.description, first_index);
  std::vector<grid::GeneratedBlock> blocks = std::move(grids.blocks);
  grids.blocks.clear();
  if (auto bg = store_background(store, grids, first_index + int(blocks.size())))
    blocks.push_back(std::move(bg->block));
  return blocks;
}

}  // namespace freeflight::coupling
