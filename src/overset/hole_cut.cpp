#include "overset/hole_cut.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "overset/box_tree.hpp"
#include "overset/tri_surface.hpp"

namespace freeflight::overset {

namespace {

Box3 bounds_of(const TriSurface& s) {
  Box3 b;
  for (const Vec3& p : s.points) b.include(p);
  return b;
}

}  // namespace

std::vector<std::optional<SolidBody>> superblock_bodies(std::span<const OversetGrid> grids,
                                                        const std::vector<std::vector<int>>& members,
                                                        std::span<const ClosingSurface> closing,
                                                        const AssemblyOptions& options) {
  std::vector<std::optional<SolidBody>> bodies(members.size());
  for (std::size_t s = 0; s < members.size(); ++s) {
    if (members[s].empty()) continue;
    const OversetGrid& first = grids[std::size_t(members[s].front())];
    std::vector<const OversetGrid*> ptrs;
    bool walls = false;
    for (int g : members[s]) {
      ptrs.push_back(&grids[std::size_t(g)]);
      walls = walls || !grids[std::size_t(g)].walls.empty();
    }
    TriSurface surface;
    if (walls) surface = wall_surface(ptrs);
    bool closed_by_deck = false;
    for (const ClosingSurface& cs : closing)
      if (cs.superblock == int(s)) {
        append(surface, cs.surface);
        closed_by_deck = true;
      }
    if (!walls && !closed_by_deck) continue;
    try {
      if (closed_by_deck) {
        // A closing sheet's points meet the wall's edge points only to the file's precision: weld them
        // (relative to the body's size) and give the sheet the walls' orientation.
        const Box3 b = bounds_of(surface);
        weld(surface, 1e-6 * norm(b.hi - b.lo));
        orient_consistently(surface);
      }
      // Whatever the closing surfaces leave open is capped.
      if (options.cap_open_surfaces && !boundary_loops(surface).empty()) cap_boundary_loops(surface);
      const Box3 b = bounds_of(surface);
      const double size = norm(b.hi - b.lo);
      const double volume = enclosed_volume(surface);
      bodies[s].emplace(std::move(surface), options.on_surface_tolerance);  // refuses an open surface
      // The walls face the flow (wall_surface), so a solid encloses a positive volume. Walls that face
      // into what they enclose bound the flow itself (a ramp floor or a duct, capped; a box walled all
      // round): that superblock is a domain, not a body, and cuts nothing. A flat wall encloses nothing.
      if (!(volume > 1e-9 * size * size * size)) bodies[s].reset();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("overset: the walls of " + first.label + " (and the blocks joined to it) " +
                                  "form a body surface that is not closed (" + e.what() +
                                  "), expected a closed surface: set [overset] cap_open_surfaces = true or "
                                  "close it with an [[overset.closing_surface]]");
    }
  }
  return bodies;
}

void cut_holes(std::span<const OversetGrid> grids, const std::vector<std::vector<int>>& members,
               const std::vector<std::optional<SolidBody>>& bodies, const Placement& at,
               std::vector<GhostedArray<int>>& marks, int hole, HoleCutMemory& memory) {
  const std::size_t superblocks = bodies.size();
  memory.inside.resize(grids.size() * superblocks);
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const OversetGrid& og = grids[g];
    const std::array<int, 3> n = og.cells();
    std::vector<std::size_t> cutters;
    for (std::size_t s = 0; s < superblocks; ++s) {
      if (int(s) == og.superblock || !bodies[s]) continue;
      // The grids of a superblock share one body, hence one pose.
      const std::size_t first = std::size_t(members[s].front());
      std::vector<char>& kept = memory.inside[g * superblocks + s];
      if (!same_bits(at.pose[g], at.pose[first])) {
        kept.clear();
        if (overlaps(at.sb_box[s], at.grid_box[g])) cutters.push_back(s);
        continue;
      }
      if (kept.empty()) {
        const SolidBody& body = *bodies[s];
        kept.assign(std::size_t(og.block0.cell_count()), 0);
        for_each_index(og.block0.cell_box(), [&](int i, int j, int k) {
          const Vec3 p = og.metrics0.centroid(i, j, k);
          if (body.bounds().contains(p) && body.classify(p) != PointSide::outside)
            kept[std::size_t(i + std::int64_t(n[0]) * (j + std::int64_t(n[1]) * k))] = 1;
        });
      }
      for_each_index(og.block0.cell_box(), [&](int i, int j, int k) {
        if (kept[std::size_t(i + std::int64_t(n[0]) * (j + std::int64_t(n[1]) * k))])
          marks[g](i, j, k) = hole;
      });
    }
    if (cutters.empty()) continue;
    for_each_index(og.block0.cell_box(), [&](int i, int j, int k) {
      if (marks[g](i, j, k) == hole) return;
      const Vec3 x = at.pose[g].apply(og.metrics0.centroid(i, j, k));
      for (std::size_t s : cutters) {
        if (!at.sb_box[s].contains(x)) continue;
        const Vec3 p = at.to_ref[std::size_t(members[s].front())].apply(x);
        const SolidBody& body = *bodies[s];
        if (!body.bounds().contains(p)) continue;
        if (body.classify(p) != PointSide::outside) {
          marks[g](i, j, k) = hole;
          break;
        }
      }
    });
  }
}

}  // namespace freeflight::overset
