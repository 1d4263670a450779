#include "overset/assembly.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "grid/index_transform.hpp"
#include "overset/box_tree.hpp"
#include "overset/donor_locator.hpp"
#include "overset/solid_body.hpp"

namespace freeflight::overset {

namespace {

using Cell = std::array<int, 3>;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Ghost cell codes (per grid, block_ghosts layers): what a ghost cell stands for.
constexpr int code_interior = -1;
constexpr int code_physical = -2;  // a physical boundary: its interior mirror image
constexpr int code_overlap = -3;   // an `overlap` patch: no valid value (it receives itself)
constexpr int invalid_value = INT_MIN;

struct GhostLink {
  int grid = 0;
  Cell cell{0, 0, 0};  // an interior cell of `grid`
};

bool interior(const std::array<int, 3>& n, const Cell& c) {
  return c[0] >= 0 && c[0] < n[0] && c[1] >= 0 && c[1] < n[1] && c[2] >= 0 && c[2] < n[2];
}

// The interior cell a physical-boundary ghost mirrors (per direction outside the block; clamped for a
// block thinner than the ghost layers).
Cell mirror_image(const std::array<int, 3>& n, Cell c) {
  for (int d = 0; d < 3; ++d) {
    if (c[d] < 0) c[d] = -c[d] - 1;
    if (c[d] >= n[d]) c[d] = 2 * n[d] - 1 - c[d];
    c[d] = std::clamp(c[d], 0, n[d] - 1);
  }
  return c;
}

Box3 transformed_box(const Box3& b, const RigidTransform& T) {
  Box3 r;
  for (int n = 0; n < 8; ++n) {
    const Vec3 p{(n & 1) ? b.hi.x : b.lo.x, (n & 2) ? b.hi.y : b.lo.y, (n & 4) ? b.hi.z : b.lo.z};
    const Vec3 q = T.apply(p);
    for (int d = 0; d < 3; ++d) {
      r.lo[d] = std::min(r.lo[d], q[d]);
      r.hi[d] = std::max(r.hi[d], q[d]);
    }
  }
  return r;
}

void grow(Box3& a, const Box3& b) {
  for (int d = 0; d < 3; ++d) {
    a.lo[d] = std::min(a.lo[d], b.lo[d]);
    a.hi[d] = std::max(a.hi[d], b.hi[d]);
  }
}

// Step marks before the fringes: a field candidate, a hole of the body cut, or a cell that never solves
// (next to an overlap patch or a cut hole) but may receive.
constexpr int mark_field = 0;
constexpr int mark_hole = 1;
constexpr int mark_forced = 2;

}  // namespace

struct Assembler::Impl {
  std::vector<OversetGrid> grids;
  std::vector<grid::BlockInterface> interfaces;
  AssemblyOptions options;
  AssemblyTimes times;

  int superblocks = 0;
  std::vector<std::vector<int>> sb_grids;        // grids of each superblock, in grid order
  std::vector<std::optional<SolidBody>> bodies;  // per superblock; none without walls
  std::vector<DonorLocator> locators;
  std::vector<GhostedArray<int>> ghost_code;  // per grid: code_* or an index into links[g]
  std::vector<std::vector<GhostLink>> links;

  // Per assemble(): poses, inverse poses, boxes in C.
  std::vector<RigidTransform> pose, to_ref;
  std::vector<Box3> grid_box, sb_box;

  Assembly result;
  bool have_previous = false;
  std::vector<GhostedArray<int>> previous_iblank;
  // The previous donor's grid and containing cell per interior cell (grid -1: none).
  std::vector<std::vector<std::pair<int, Cell>>> previous_donor;

  std::int64_t flat(int g, const Cell& c) const {
    const auto n = grids[std::size_t(g)].cells();
    return c[0] + std::int64_t(n[0]) * (c[1] + std::int64_t(n[1]) * c[2]);
  }

  // The value of `arr` (per grid) at cell c of grid h as a stencil member sees it: interior cells
  // directly, interface ghosts from the neighbour, physical ghosts from their mirror image; overlap
  // ghosts and cells beyond the ghost layers: invalid_value.
  int member_value(int h, const Cell& c, const std::vector<GhostedArray<int>>& arr) const {
    const auto n = grids[std::size_t(h)].cells();
    if (interior(n, c)) return arr[std::size_t(h)](c[0], c[1], c[2]);
    const auto& codes = ghost_code[std::size_t(h)];
    if (!codes.layout().with_ghosts().contains(c[0], c[1], c[2])) return invalid_value;
    const int code = codes(c[0], c[1], c[2]);
    if (code == code_overlap) return invalid_value;
    if (code >= 0) {
      const GhostLink& l = links[std::size_t(h)][std::size_t(code)];
      return arr[std::size_t(l.grid)](l.cell[0], l.cell[1], l.cell[2]);
    }
    const Cell m = mirror_image(n, c);
    return arr[std::size_t(h)](m[0], m[1], m[2]);
  }

  // The cell `s` steps from c along direction d, across interfaces (nullopt at physical and overlap
  // boundaries and beyond the ghost layers).
  std::optional<std::pair<int, Cell>> step(int g, Cell c, int d, int s) const {
    const auto n = grids[std::size_t(g)].cells();
    c[std::size_t(d)] += s;
    if (interior(n, c)) return std::pair{g, c};
    const auto& codes = ghost_code[std::size_t(g)];
    if (!codes.layout().with_ghosts().contains(c[0], c[1], c[2])) return std::nullopt;
    const int code = codes(c[0], c[1], c[2]);
    if (code < 0) return std::nullopt;
    const GhostLink& l = links[std::size_t(g)][std::size_t(code)];
    return std::pair{l.grid, l.cell};
  }

  // Whether some cell within `layers` steps of c along one index direction satisfies pred(grid, cell).
  template <class P>
  bool near(int g, const Cell& c, int layers, P&& pred) const {
    for (int d = 0; d < 3; ++d)
      for (int sgn = -1; sgn <= 1; sgn += 2)
        for (int s = 1; s <= layers; ++s) {
          const auto t = step(g, c, d, sgn * s);
          if (!t) break;
          if (pred(t->first, t->second)) return true;
        }
    return false;
  }

  void build_bodies(const std::vector<ClosingSurface>& closing);
  void build_ghost_map();
  void compute_boxes(std::span<const RigidTransform> poses);
  std::vector<GhostedArray<int>> cut_holes();
  void minimise_overlap(std::vector<GhostedArray<int>>& marks);
  void mark_fringes(const std::vector<GhostedArray<int>>& marks);
  void search_donors();

  struct Found {
    Donor donor;
    Cell cell{0, 0, 0};
    int non_field = 0;
  };
  std::optional<Found> find_donor(int g, const Cell& c, const Vec3& x_c) const;
};

void Assembler::Impl::build_bodies(const std::vector<ClosingSurface>& closing) {
  for (const OversetGrid& g : grids) superblocks = std::max(superblocks, g.superblock + 1);
  sb_grids.assign(std::size_t(superblocks), {});
  for (std::size_t g = 0; g < grids.size(); ++g) {
    if (grids[g].superblock < 0)
      throw std::invalid_argument("overset grid " + grids[g].label + ": negative superblock");
    sb_grids[std::size_t(grids[g].superblock)].push_back(int(g));
  }
  bodies.resize(std::size_t(superblocks));
  for (int s = 0; s < superblocks; ++s) {
    const auto& members = sb_grids[std::size_t(s)];
    if (members.empty()) continue;
    const OversetGrid& first = grids[std::size_t(members.front())];
    std::vector<const OversetGrid*> ptrs;
    bool walls = false;
    for (int g : members) {
      const OversetGrid& og = grids[std::size_t(g)];
      if (og.body != first.body)
        throw std::invalid_argument("overset: the grids of one superblock move with different bodies (" +
                                    first.label + " and " + og.label + ")");
      ptrs.push_back(&og);
      walls = walls || !og.walls.empty();
    }
    TriSurface surface;
    if (walls) surface = wall_surface(ptrs);
    bool closed_by_deck = false;
    for (const ClosingSurface& cs : closing)
      if (cs.superblock == s) {
        append(surface, cs.surface);
        closed_by_deck = true;
      }
    if (!walls && !closed_by_deck) continue;
    try {
      if (closed_by_deck) {
        // A closing sheet's points meet the wall's edge points only to the file's precision: weld them
        // (relative to the body's size) and give the sheet the walls' orientation.
        Box3 b;
        for (const Vec3& p : surface.points)
          for (int d = 0; d < 3; ++d) {
            b.lo[d] = std::min(b.lo[d], p[d]);
            b.hi[d] = std::max(b.hi[d], p[d]);
          }
        weld(surface, 1e-6 * norm(b.hi - b.lo));
        orient_consistently(surface);
      }
      // Whatever the closing surfaces leave open is capped.
      if (options.cap_open_surfaces && !boundary_loops(surface).empty()) cap_boundary_loops(surface);
      bodies[std::size_t(s)].emplace(std::move(surface), options.on_surface_tolerance);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("overset: the body surface of " + first.label +
                                  "'s superblock cannot be closed: " + e.what());
    }
  }
}

void Assembler::Impl::build_ghost_map() {
  const int ng = grid::block_ghosts;
  ghost_code.clear();
  links.assign(grids.size(), {});
  for (const OversetGrid& og : grids) {
    GhostedArray<int> codes(og.cells(), ng, 1, code_physical);
    for_each_index(og.block0.cell_box(), [&](int i, int j, int k) { codes(i, j, k) = code_interior; });
    ghost_code.push_back(std::move(codes));
  }
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const auto n = grids[g].cells();
    for (const FacePatch& p : grids[g].overlap) {
      const int d = grid::side_dir(p.side);
      IndexBox box = p.cells;
      for (int e = 0; e < 3; ++e) {
        box.lo[e] = std::max(box.lo[e], 0);
        box.hi[e] = std::min(box.hi[e], n[e]);
      }
      box.lo[d] = grid::side_is_high(p.side) ? n[d] : -ng;
      box.hi[d] = box.lo[d] + ng;
      for_each_index(box, [&](int i, int j, int k) { ghost_code[g](i, j, k) = code_overlap; });
    }
  }
  for (const grid::BlockInterface& f : interfaces) {
    if (f.block < 0 || f.block >= int(grids.size()) || f.donor < 0 || f.donor >= int(grids.size())) continue;
    const int d = grid::side_dir(f.side);
    const int out = grid::side_is_high(f.side) ? 1 : -1;
    const auto nd = grids[std::size_t(f.donor)].cells();
    const IndexBox first = grid::first_ghost_layer(f);
    for (int l = 1; l <= ng; ++l) {
      IndexBox layer = first;
      layer.lo[d] += out * (l - 1);
      layer.hi[d] += out * (l - 1);
      for_each_index(layer, [&](int i, int j, int k) {
        Cell c{i, j, k};
        Cell t = f.to_donor.cell(c);
        if (!interior(nd, t)) {
          // A donor thinner than the ghost layers: follow the first layer.
          c[std::size_t(d)] -= out * (l - 1);
          t = f.to_donor.cell(c);
        }
        if (!interior(nd, t)) return;
        auto& list = links[std::size_t(f.block)];
        ghost_code[std::size_t(f.block)](i, j, k) = int(list.size());
        list.push_back({f.donor, t});
      });
    }
  }
}

void Assembler::Impl::compute_boxes(std::span<const RigidTransform> poses) {
  pose.assign(poses.begin(), poses.end());
  to_ref.resize(grids.size());
  grid_box.assign(grids.size(), Box3{});
  sb_box.assign(std::size_t(superblocks), Box3{});
  for (std::size_t g = 0; g < grids.size(); ++g) {
    to_ref[g] = inverse(pose[g]);
    grid_box[g] = transformed_box(locators[g].bounds(), pose[g]);
    grow(sb_box[std::size_t(grids[g].superblock)], grid_box[g]);
  }
}

std::vector<GhostedArray<int>> Assembler::Impl::cut_holes() {
  std::vector<GhostedArray<int>> marks;
  for (const OversetGrid& og : grids) marks.emplace_back(og.cells(), grid::block_ghosts, 1, mark_field);
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const OversetGrid& og = grids[g];
    std::vector<int> cutters;
    for (int s = 0; s < superblocks; ++s)
      if (s != og.superblock && bodies[std::size_t(s)] && overlaps(sb_box[std::size_t(s)], grid_box[g]))
        cutters.push_back(s);
    if (cutters.empty()) continue;
    for_each_index(og.block0.cell_box(), [&](int i, int j, int k) {
      const Vec3 x = pose[g].apply(og.metrics0.centroid(i, j, k));
      for (int s : cutters) {
        if (!sb_box[std::size_t(s)].contains(x)) continue;
        const int h = sb_grids[std::size_t(s)].front();
        const Vec3 p = to_ref[std::size_t(h)].apply(x);
        const SolidBody& body = *bodies[std::size_t(s)];
        if (!body.bounds().contains(p)) continue;
        if (body.classify(p) != PointSide::outside) {
          marks[g](i, j, k) = mark_hole;
          break;
        }
      }
    });
  }
  // Cells next to a cut hole and next to an overlap patch never solve.
  std::vector<GhostedArray<int>> forced = marks;
  const int L = options.fringe_layers;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const OversetGrid& og = grids[g];
    const auto n = og.cells();
    for_each_index(og.block0.cell_box(), [&](int i, int j, int k) {
      if (marks[g](i, j, k) != mark_field) return;
      if (near(int(g), {i, j, k}, L,
               [&](int h, const Cell& t) { return marks[std::size_t(h)](t[0], t[1], t[2]) == mark_hole; }))
        forced[g](i, j, k) = mark_forced;
    });
    for (const FacePatch& p : og.overlap) {
      const int d = grid::side_dir(p.side);
      IndexBox box = p.cells;
      for (int e = 0; e < 3; ++e) {
        box.lo[e] = std::max(box.lo[e], 0);
        box.hi[e] = std::min(box.hi[e], n[e]);
      }
      box.lo[d] = grid::side_is_high(p.side) ? std::max(0, n[d] - L) : 0;
      box.hi[d] = grid::side_is_high(p.side) ? n[d] : std::min(n[d], L);
      for_each_index(box, [&](int i, int j, int k) {
        if (forced[g](i, j, k) == mark_field) forced[g](i, j, k) = mark_forced;
      });
    }
  }
  return forced;
}

void Assembler::Impl::minimise_overlap(std::vector<GhostedArray<int>>& marks) {
  // Decided on the marks of the cut (not on other losers), so that the order of the grids does not
  // matter; losers are marked forced afterwards. A winner's stencil must lie in its grid's deep field:
  // field cells with no non-field cell within fringe_layers along an index direction. The loser's
  // receivers then stay fringe_layers cells away from the winner's own fringes, whose donors in the
  // losing grid therefore remain field cells (clean stencils both ways).
  const int L = options.fringe_layers;
  std::vector<GhostedArray<int>> deep;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    deep.emplace_back(grids[g].cells(), grid::block_ghosts, 1, 0);
    for_each_index(grids[g].block0.cell_box(), [&](int i, int j, int k) {
      deep[g](i, j, k) =
          marks[g](i, j, k) == mark_field && !near(int(g), {i, j, k}, L, [&](int h, const Cell& t) {
            return marks[std::size_t(h)](t[0], t[1], t[2]) != mark_field;
          });
    });
  }
  std::vector<std::vector<Cell>> losers(grids.size());
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const OversetGrid& og = grids[g];
    std::vector<int> others;
    for (std::size_t h = 0; h < grids.size(); ++h)
      if (grids[h].superblock != og.superblock && overlaps(grid_box[h], grid_box[g]))
        others.push_back(int(h));
    if (others.empty()) continue;
    std::vector<std::optional<Cell>> hint(grids.size());
    for_each_index(og.block0.cell_box(), [&](int i, int j, int k) {
      if (marks[g](i, j, k) != mark_field) return;
      const Vec3 x = pose[g].apply(og.metrics0.centroid(i, j, k));
      const double vol = og.metrics0.volume(i, j, k);
      for (int h : others) {
        if (!grid_box[std::size_t(h)].contains(x)) continue;
        const Vec3 p = to_ref[std::size_t(h)].apply(x);
        const DonorLocator& loc = locators[std::size_t(h)];
        if (!loc.bounds().contains(p)) continue;
        const auto found = loc.locate(p, hint[std::size_t(h)]);
        if (!found) continue;
        hint[std::size_t(h)] = found->cell;
        const OversetGrid& oh = grids[std::size_t(h)];
        const Cell& d = found->cell;
        const bool wins = oh.priority > og.priority ||
                          (oh.priority == og.priority && oh.metrics0.volume(d[0], d[1], d[2]) < vol);
        if (!wins) continue;
        bool clean = true;
        const Cell& b = found->stencil.base;
        for (int m = 0; m < 8 && clean; ++m)
          clean = member_value(h, {b[0] + (m & 1), b[1] + ((m >> 1) & 1), b[2] + ((m >> 2) & 1)}, deep) == 1;
        if (!clean) continue;
        losers[g].push_back({i, j, k});
        break;
      }
    });
  }
  for (std::size_t g = 0; g < grids.size(); ++g)
    for (const Cell& c : losers[g]) marks[g](c[0], c[1], c[2]) = mark_forced;
}

void Assembler::Impl::mark_fringes(const std::vector<GhostedArray<int>>& marks) {
  auto& iblank = result.iblank;
  iblank.clear();
  for (const OversetGrid& og : grids)
    iblank.emplace_back(og.cells(), grid::block_ghosts, 1, grid::iblank_active);
  const int L = options.fringe_layers;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    for_each_index(grids[g].block0.cell_box(), [&](int i, int j, int k) {
      const int m = marks[g](i, j, k);
      if (m == mark_field) return;
      const bool receives = m != mark_hole && near(int(g), {i, j, k}, L, [&](int h, const Cell& t) {
                              return marks[std::size_t(h)](t[0], t[1], t[2]) == mark_field;
                            });
      iblank[g](i, j, k) = receives ? grid::iblank_fringe : grid::iblank_hole;
    });
  }
  // Ghosts over interfaces carry the neighbour's value.
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const auto& codes = ghost_code[g];
    for_each_index(codes.layout().with_ghosts(), [&](int i, int j, int k) {
      const int code = codes(i, j, k);
      if (code < 0) return;
      const GhostLink& l = links[g][std::size_t(code)];
      iblank[g](i, j, k) = iblank[std::size_t(l.grid)](l.cell[0], l.cell[1], l.cell[2]);
    });
  }
}

std::optional<Assembler::Impl::Found> Assembler::Impl::find_donor(int g, const Cell& c, const Vec3& x) const {
  const int sb = grids[std::size_t(g)].superblock;
  const auto& prev = previous_donor[std::size_t(g)];
  const std::pair<int, Cell>* hint = nullptr;
  if (!prev.empty() && prev[std::size_t(flat(g, c))].first >= 0) hint = &prev[std::size_t(flat(g, c))];
  std::optional<Found> best;
  // Lower is better: receivers among the members, then -priority, then the containing cell's volume.
  std::tuple<int, int, double> best_key{INT_MAX, INT_MAX, 1e300};
  for (std::size_t h = 0; h < grids.size(); ++h) {
    const OversetGrid& oh = grids[h];
    if (oh.superblock == sb || !grid_box[h].contains(x)) continue;
    const Vec3 p = to_ref[h].apply(x);
    if (!locators[h].bounds().contains(p)) continue;
    std::optional<Cell> start;
    if (hint && hint->first == int(h)) start = hint->second;
    const auto found = locators[h].locate(p, start);
    if (!found) continue;
    int non_field = 0;
    bool valid = true;
    const Cell& b = found->stencil.base;
    for (int m = 0; m < 8 && valid; ++m) {
      const int v =
          member_value(int(h), {b[0] + (m & 1), b[1] + ((m >> 1) & 1), b[2] + ((m >> 2) & 1)}, result.iblank);
      if (v == invalid_value || v == grid::iblank_hole) valid = false;
      if (v == grid::iblank_fringe) ++non_field;
    }
    if (!valid) continue;
    const Cell& d = found->cell;
    const std::tuple<int, int, double> key{non_field, -oh.priority, oh.metrics0.volume(d[0], d[1], d[2])};
    if (key < best_key) {
      best_key = key;
      Found f;
      f.donor.grid = int(h);
      f.donor.base = b;
      f.donor.weights = found->stencil.weights;
      f.cell = d;
      f.non_field = non_field;
      best = f;
    }
  }
  return best;
}

void Assembler::Impl::search_donors() {
  result.receivers.clear();
  result.fresh.clear();
  std::vector<std::vector<std::pair<int, Cell>>> donors(grids.size());
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const OversetGrid& og = grids[g];
    donors[g].assign(std::size_t(og.block0.cell_count()), {-1, Cell{0, 0, 0}});
    for_each_index(og.block0.cell_box(), [&](int i, int j, int k) {
      const int ib = result.iblank[g](i, j, k);
      const bool fresh =
          have_previous && ib != grid::iblank_hole && previous_iblank[g](i, j, k) == grid::iblank_hole;
      if (ib != grid::iblank_fringe && !fresh) return;
      const Cell c{i, j, k};
      const Vec3 x = pose[g].apply(og.metrics0.centroid(i, j, k));
      const auto found = find_donor(int(g), c, x);
      if (found) donors[g][std::size_t(flat(int(g), c))] = {found->donor.grid, found->cell};
      if (ib == grid::iblank_fringe) {
        Receiver r;
        r.grid = int(g);
        r.cell = c;
        r.position = x;
        if (found) {
          r.donor = found->donor;
          r.non_field_members = found->non_field;
        } else {
          r.orphan = true;
        }
        result.receivers.push_back(r);
      }
      if (fresh) {
        FreshCell f;
        f.grid = int(g);
        f.cell = c;
        f.has_donor = bool(found);
        if (found) f.donor = found->donor;
        result.fresh.push_back(f);
      }
      ++times.donor_searches;
    });
  }
  previous_donor = std::move(donors);
}

Assembler::Assembler(std::vector<OversetGrid> grids, std::vector<grid::BlockInterface> interfaces,
                     std::vector<ClosingSurface> closing, AssemblyOptions options)
    : m_impl(std::make_unique<Impl>()) {
  Impl& m = *m_impl;
  m.grids = std::move(grids);
  m.interfaces = std::move(interfaces);
  m.options = options;
  if (m.options.fringe_layers < 1) throw std::invalid_argument("overset: fringe_layers must be at least 1");
  m.build_bodies(closing);
  m.locators.reserve(m.grids.size());
  for (const OversetGrid& g : m.grids) m.locators.emplace_back(g);
  m.build_ghost_map();
  m.previous_donor.assign(m.grids.size(), {});
}

Assembler::~Assembler() = default;
Assembler::Assembler(Assembler&&) noexcept = default;
Assembler& Assembler::operator=(Assembler&&) noexcept = default;

const Assembly& Assembler::assemble(std::span<const RigidTransform> poses) {
  Impl& m = *m_impl;
  if (poses.size() != m.grids.size())
    throw std::invalid_argument("overset: assemble() needs one pose per grid (" +
                                std::to_string(m.grids.size()) + "), got " + std::to_string(poses.size()));
  auto t0 = Clock::now();
  m.compute_boxes(poses);
  m.times.boxes += seconds_since(t0);

  t0 = Clock::now();
  auto marks = m.cut_holes();
  m.times.hole_cut += seconds_since(t0);

  t0 = Clock::now();
  if (m.options.minimise_overlap) m.minimise_overlap(marks);
  m.times.overlap += seconds_since(t0);

  t0 = Clock::now();
  m.mark_fringes(marks);
  m.times.fringes += seconds_since(t0);

  t0 = Clock::now();
  m.search_donors();
  m.times.donor_search += seconds_since(t0);

  AssemblyStats& st = m.result.stats;
  st = {};
  for (std::size_t g = 0; g < m.grids.size(); ++g)
    for_each_index(m.grids[g].block0.cell_box(), [&](int i, int j, int k) {
      if (m.result.iblank[g](i, j, k) == grid::iblank_hole) ++st.holes;
    });
  for (const Receiver& r : m.result.receivers) {
    ++st.receivers;
    if (r.orphan) ++st.orphans;
    if (!r.orphan && r.non_field_members > 0) ++st.stencils_with_receivers;
  }
  st.fresh = std::int64_t(m.result.fresh.size());
  m.previous_iblank = m.result.iblank;
  m.have_previous = true;
  ++m.times.assemblies;
  return m.result;
}

const std::vector<OversetGrid>& Assembler::grids() const { return m_impl->grids; }
const AssemblyTimes& Assembler::times() const { return m_impl->times; }
const AssemblyOptions& Assembler::options() const { return m_impl->options; }

}  // namespace freeflight::overset
