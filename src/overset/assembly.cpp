#include "overset/assembly.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "overset/box_tree.hpp"
#include "overset/donor_locator.hpp"
#include "overset/fringe_marking.hpp"
#include "overset/hole_cut.hpp"
#include "overset/solid_body.hpp"

namespace freeflight::overset {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Box3 transformed_box(const Box3& b, const RigidTransform& T) {
  Box3 r;
  for (int n = 0; n < 8; ++n) {
    const Vec3 p{(n & 1) ? b.hi.x : b.lo.x, (n & 2) ? b.hi.y : b.lo.y, (n & 4) ? b.hi.z : b.lo.z};
    r.include(T.apply(p));
  }
  return r;
}

}  // namespace

struct Assembler::Impl {
  std::vector<OversetGrid> grids;
  AssemblyOptions options;
  AssemblyTimes times;

  std::vector<std::vector<int>> sb_grids;        // grids of each superblock, in grid order
  std::vector<std::optional<SolidBody>> bodies;  // per superblock; none without walls
  std::vector<DonorLocator> locators;
  std::vector<double> smallest_volume;  // per grid: its smallest interior cell's reference volume
  std::vector<double> largest_volume;   // and its largest
  CellNeighbours neighbours;
  Placement at;  // of the current assemble()
  HoleCutMemory hole_memory;
  KeptByMarks never_solving_kept, fringes_kept;  // mark_never_solving's and fringe_iblank's, per grid
  // The poses of the previous assemble() calls, the latest first (at most 2): the fresh cells' time levels.
  std::vector<std::vector<RigidTransform>> pose_history;

  Assembly result;
  bool have_previous = false;
  std::vector<GhostedArray<int>> previous_iblank;
  // The previous donor's grid and containing cell per interior cell (grid -1: none).
  std::vector<std::vector<std::pair<int, Cell>>> previous_donor;
  // The donor searches of grid g's receivers and fresh cells in a grid h of the same pose (one rigid
  // body's), made in their shared reference frame: kept, per flat cell of g, while the two keep the same
  // pose (only the stencil members' iblank is looked at again). [g * grids + h].
  std::vector<std::unordered_map<std::int64_t, std::optional<grid::CellLocation>>> same_frame_donors;

  // Overlap minimisation's searches of grid g's cell centres in grid h, kept while neither grid moves
  // (bit for bit the same poses: background boxes, or bodies at rest), or for as long as the two have
  // the same pose (grids of one rigid body: the searches are then made in the shared reference frame,
  // with the reference centres themselves, so that no pose enters them): the same point gives the same
  // cell, so only the decisions are taken again. Per flat cell of g.
  struct PairSearch {
    bool same_frame = false;  // searched in the reference frame g and h share
    RigidTransform pose_g, pose_h;
    std::vector<char> state;  // 0: not searched, 1: outside h, 2: inside (hit), 3: inside, base known
    std::vector<grid::CellHit> hit;
    std::vector<Cell> base;
  };
  std::vector<PairSearch> pair_search;  // [g * grids + h]

  // Overlap minimisation's decisions for a grid whose every possible winner has its pose (the grids of one
  // rigid body: a pinned store's among themselves, step after step) depend only on the marks of the cut of
  // its superblock and of the winners' superblocks: kept while those marks stay the same, as is each
  // grid's deep field while its superblock's marks do.
  struct OverlapMemory {
    std::vector<GhostedArray<int>> marks;   // the marks of the cut at the last minimisation, per grid
    std::vector<GhostedArray<int>> deep;    // their deep field
    std::vector<std::vector<Cell>> losers;  // the cells of each grid that lost then
    std::vector<std::vector<int>> winners;  // the grids that may win a cell of it (all of its pose)
    std::vector<char> kept;                 // its losers hold while those marks and poses do
  } overlap_memory;
  PairSearch& pair(std::size_t g, std::size_t h) {
    PairSearch& ps = pair_search[g * grids.size() + h];
    const std::size_t n = std::size_t(grids[g].block0.cell_count());
    const bool same_frame = same_bits(at.pose[g], at.pose[h]);
    const bool kept = ps.state.size() == n && ps.same_frame == same_frame &&
                      (same_frame || (same_bits(ps.pose_g, at.pose[g]) && same_bits(ps.pose_h, at.pose[h])));
    if (!kept) {
      ps.same_frame = same_frame;
      ps.pose_g = at.pose[g];
      ps.pose_h = at.pose[h];
      ps.state.assign(n, 0);
      ps.hit.resize(n);
      ps.base.resize(n);
    }
    return ps;
  }

  // Per receiver grid g: the grids its donors are searched in, those of its own assembly first (its super
  // dynamic group, or its rigid body without one), each part in grid order; own_grids[g] of them are its
  // own.
  std::vector<std::vector<int>> donor_order;
  std::vector<std::size_t> own_grids;
  void order_donor_grids();

  std::int64_t flat(int g, const Cell& c) const {
    const auto n = grids[std::size_t(g)].cells();
    return c[0] + std::int64_t(n[0]) * (c[1] + std::int64_t(n[1]) * c[2]);
  }

  void compute_boxes(std::span<const RigidTransform> poses);
  void minimise_overlap(std::vector<GhostedArray<int>>& marks);
  void search_donors();

  struct Found {
    Donor donor;
    Cell cell{0, 0, 0};
    int non_field = 0;
    bool partial = false;  // hole members dropped, the weights renormalised
  };
  std::optional<Found> find_donor(int g, const Cell& c, const Vec3& x_c);
  // The stencil with the weights of its current hole members moved onto the others (as a partial
  // stencil); unchanged when it has none, or when all its weight lies on holes.
  Donor without_holes(int h, Donor d) const;
};

Donor Assembler::Impl::without_holes(int h, Donor d) const {
  double lost = 0.0;
  std::array<double, 8> w = d.weights;
  for (int m = 0; m < 8; ++m) {
    const Cell member{d.base[0] + (m & 1), d.base[1] + ((m >> 1) & 1), d.base[2] + ((m >> 2) & 1)};
    if (neighbours.member_value(h, member, result.iblank) != grid::iblank_hole) continue;
    lost += w[std::size_t(m)];
    w[std::size_t(m)] = 0.0;
  }
  if (lost == 0.0 || !(1.0 - lost > 1e-6)) return d;
  for (double& wm : w) wm /= 1.0 - lost;
  d.weights = w;
  return d;
}

void Assembler::Impl::compute_boxes(std::span<const RigidTransform> poses) {
  at.pose.assign(poses.begin(), poses.end());
  at.to_ref.resize(grids.size());
  at.grid_box.assign(grids.size(), Box3{});
  at.sb_box.assign(sb_grids.size(), Box3{});
  for (std::size_t g = 0; g < grids.size(); ++g) {
    at.to_ref[g] = inverse(at.pose[g]);
    at.grid_box[g] = transformed_box(locators[g].bounds(), at.pose[g]);
    at.sb_box[std::size_t(grids[g].superblock)].include(at.grid_box[g]);
  }
}

void Assembler::Impl::minimise_overlap(std::vector<GhostedArray<int>>& marks) {
  // Decided on the marks of the cut (not on other losers), so that the order of the grids does not
  // matter; losers are marked forced afterwards. A winner's stencil must lie in its grid's deep field:
  // field cells with no non-field cell within fringe_layers along an index direction. The loser's
  // receivers then stay fringe_layers cells away from the winner's own fringes, whose donors in the
  // losing grid therefore remain field cells (clean stencils both ways).
  OverlapMemory& mem = overlap_memory;
  const std::size_t n = grids.size();
  const bool have = mem.marks.size() == n;
  std::vector<char> sb_changed(sb_grids.size(), have ? 0 : 1);
  if (have)
    for (std::size_t g = 0; g < n; ++g)
      if (mem.marks[g].storage() != marks[g].storage()) sb_changed[std::size_t(grids[g].superblock)] = 1;
  const auto changed = [&](std::size_t g) { return sb_changed[std::size_t(grids[g].superblock)] != 0; };
  std::vector<GhostedArray<int>> deep(n);
  for (std::size_t g = 0; g < n; ++g)
    deep[g] = have && !changed(g) ? std::move(mem.deep[g])
                                  : deep_field_of(grids, neighbours, options.fringe_layers, marks, int(g));
  std::vector<std::vector<Cell>> losers(n);
  mem.winners.resize(n);
  mem.kept.resize(n, 0);
  for (std::size_t g = 0; g < n; ++g) {
    const OversetGrid& og = grids[g];
    const auto same_pose = [&](int h) { return same_bits(at.pose[g], at.pose[std::size_t(h)]); };
    if (have && mem.kept[g] && !changed(g) &&
        std::all_of(mem.winners[g].begin(), mem.winners[g].end(),
                    [&](int h) { return !changed(std::size_t(h)) && same_pose(h); })) {
      losers[g] = std::move(mem.losers[g]);
      continue;
    }
    std::vector<int> others;
    for (std::size_t h = 0; h < n; ++h)
      if (grids[h].superblock != og.superblock && overlaps(at.grid_box[h], at.grid_box[g]))
        others.push_back(int(h));
    // The grids that may win one of its cells (a higher priority, or a finer cell somewhere), wherever
    // they are now: when they all share its pose (their boxes then overlap its box or not for good), the
    // decisions below hold for as long as the marks do.
    mem.winners[g].clear();
    mem.kept[g] = 1;
    for (std::size_t h = 0; h < n; ++h) {
      const OversetGrid& oh = grids[h];
      if (oh.superblock == og.superblock || oh.priority < og.priority ||
          (oh.priority == og.priority && !(smallest_volume[h] < largest_volume[g])))
        continue;
      mem.winners[g].push_back(int(h));
      if (!same_pose(int(h))) mem.kept[g] = 0;
    }
    if (others.empty()) continue;
    // Any winner makes the cell a loser: the cheap searches first (rectilinear grids, such as the interface
    // mesh over a background's core), so that most cells stop before the curvilinear grids' searches.
    std::stable_partition(others.begin(), others.end(),
                          [&](int h) { return locators[std::size_t(h)].rectilinear(); });
    std::vector<std::optional<Cell>> hint(grids.size());
    std::vector<PairSearch*> searches(grids.size(), nullptr);
    for (int h : others) searches[std::size_t(h)] = &pair(g, std::size_t(h));
    for_each_index(og.block0.cell_box(), [&](int i, int j, int k) {
      if (marks[g](i, j, k) != mark_field) return;
      const std::size_t f = std::size_t(flat(int(g), {i, j, k}));
      const Vec3 x0 = og.metrics0.centroid(i, j, k);
      const Vec3 x = at.pose[g].apply(x0);
      const double vol = og.metrics0.volume(i, j, k);
      for (int h : others) {
        // A grid whose every cell is at least as large as this one, at no higher priority, cannot win:
        // no search needed (its searches are the most part of the overlap's: a fine store grid in a
        // coarse background).
        const OversetGrid& oh = grids[std::size_t(h)];
        if (oh.priority < og.priority ||
            (oh.priority == og.priority && !(smallest_volume[std::size_t(h)] < vol)))
          continue;
        PairSearch& ps = *searches[std::size_t(h)];
        const Vec3 p = ps.same_frame ? x0 : at.to_ref[std::size_t(h)].apply(x);
        const DonorLocator& loc = locators[std::size_t(h)];
        if (ps.state[f] == 0) {
          std::optional<grid::CellHit> found;
          if ((ps.same_frame || at.grid_box[std::size_t(h)].contains(x)) && loc.bounds().contains(p))
            found = loc.containing_cell(p, hint[std::size_t(h)]);
          ps.state[f] = found ? 2 : 1;
          if (found) ps.hit[f] = *found;
        }
        if (ps.state[f] == 1) continue;
        hint[std::size_t(h)] = ps.hit[f].cell;
        const Cell& d = ps.hit[f].cell;
        const bool wins = oh.priority > og.priority ||
                          (oh.priority == og.priority && oh.metrics0.volume(d[0], d[1], d[2]) < vol);
        if (!wins) continue;
        if (ps.state[f] == 2) {  // only for a winner: the stencil costs a second walk
          ps.base[f] = loc.stencil(p, ps.hit[f]).base;
          ps.state[f] = 3;
        }
        bool clean = true;
        const Cell& b = ps.base[f];
        for (int m = 0; m < 8 && clean; ++m)
          clean = neighbours.member_value(h, {b[0] + (m & 1), b[1] + ((m >> 1) & 1), b[2] + ((m >> 2) & 1)},
                                          deep) == 1;
        if (!clean) continue;
        losers[g].push_back({i, j, k});
        break;
      }
    });
  }
  mem.marks.resize(n);
  for (std::size_t g = 0; g < n; ++g) mem.marks[g] = marks[g];
  mem.deep = std::move(deep);
  for (std::size_t g = 0; g < n; ++g)
    for (const Cell& c : losers[g]) marks[g](c[0], c[1], c[2]) = mark_forced;
  mem.losers = std::move(losers);
}

std::optional<Assembler::Impl::Found> Assembler::Impl::find_donor(int g, const Cell& c, const Vec3& x) {
  const int sb = grids[std::size_t(g)].superblock;
  const auto& prev = previous_donor[std::size_t(g)];
  const std::pair<int, Cell>* hint = nullptr;
  if (!prev.empty() && prev[std::size_t(flat(g, c))].first >= 0) hint = &prev[std::size_t(flat(g, c))];
  std::optional<Found> best;
  // Lower is better: a grid of the receiver's own assembly (its super dynamic group, or its rigid body
  // without one: a store's body, fin and interface grids) before any other, so that how a store's grids
  // interpolate among themselves does not depend on how the store lies in a background (at a fin-body
  // junction no grid offers a clean stencil, and a coarse background's clean one would win there at some
  // attitudes and not at others); then a clean stencil (every member solving) before a compromised one
  // (receivers among its members, or hole members dropped); then -priority, then the containing cell's
  // volume, so that among compromised stencils the finer grid's wins (a junction's own grids, not a chain
  // through a background many times coarser); then the weight lost to holes and the receivers among the
  // members.
  std::tuple<int, int, int, double, double, int> best_key{INT_MAX, INT_MAX, INT_MAX, 1e300, 1e300, INT_MAX};
  const std::vector<int>& order = donor_order[std::size_t(g)];
  for (std::size_t n = 0; n < order.size(); ++n) {
    // Once a grid of its own assembly gives a stencil, no other grid can win: none is searched.
    if (n == own_grids[std::size_t(g)] && best) break;
    const std::size_t h = std::size_t(order[n]);
    const OversetGrid& oh = grids[h];
    const int foreign = n < own_grids[std::size_t(g)] ? 0 : 1;
    // Grids of one rigid body (the same pose): searched in their shared reference frame, as the overlap
    // minimisation did.
    const bool same_frame = same_bits(at.pose[std::size_t(g)], at.pose[h]);
    if (oh.superblock == sb || !(same_frame || at.grid_box[h].contains(x))) continue;
    const Vec3 p =
        same_frame ? grids[std::size_t(g)].metrics0.centroid(c[0], c[1], c[2]) : at.to_ref[h].apply(x);
    if (!locators[h].bounds().contains(p)) continue;
    std::optional<Cell> start;
    if (hint && hint->first == int(h)) start = hint->second;
    std::optional<grid::CellLocation> found;
    if (same_frame) {
      auto& kept = same_frame_donors[std::size_t(g) * grids.size() + h];
      auto it = kept.find(flat(g, c));
      if (it == kept.end()) it = kept.emplace(flat(g, c), locators[h].locate(p, start)).first;
      found = it->second;
    } else {
      found = locators[h].locate(p, start);
    }
    if (!found) continue;
    int non_field = 0;
    bool valid = true;
    bool partial = false;
    double lost = 0.0;  // the weight of hole members
    std::array<double, 8> w = found->stencil.weights;
    const Cell& b = found->stencil.base;
    for (int m = 0; m < 8 && valid; ++m) {
      const int v = neighbours.member_value(
          int(h), {b[0] + (m & 1), b[1] + ((m >> 1) & 1), b[2] + ((m >> 2) & 1)}, result.iblank);
      if (v == invalid_value) valid = false;
      if (v == grid::iblank_fringe) ++non_field;
      if (v == grid::iblank_hole) {
        // Where a fin's root meets the body, each grid's cells next to the junction lie beside holes the
        // other cut: no clean stencil exists either way. The members that are not holes, their weights
        // renormalised, still interpolate (a convex combination of the donor's values, first order
        // instead of second) - better than an orphan filled from its neighbours.
        partial = true;
        lost += w[std::size_t(m)];
        w[std::size_t(m)] = 0.0;
      }
    }
    if (!valid) continue;
    if (partial) {
      const double kept = 1.0 - lost;
      if (!(kept > 1e-6)) continue;  // all the weight on holes: nothing to interpolate from
      for (double& wm : w) wm /= kept;
    }
    const Cell& d = found->cell;
    const std::tuple<int, int, int, double, double, int> key{
        foreign,  partial || non_field > 0 ? 1 : 0, -oh.priority, oh.metrics0.volume(d[0], d[1], d[2]), lost,
        non_field};
    if (key < best_key) {
      best_key = key;
      Found f;
      f.donor.grid = int(h);
      f.donor.base = b;
      f.donor.weights = w;
      f.cell = d;
      f.non_field = non_field;
      f.partial = partial;
      best = f;
    }
  }
  return best;
}

void Assembler::Impl::order_donor_grids() {
  donor_order.assign(grids.size(), {});
  own_grids.assign(grids.size(), 0);
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const OversetGrid& og = grids[g];
    const auto own = [&](const OversetGrid& oh) {
      return og.group >= 0 ? oh.group == og.group : og.body >= 0 && oh.body == og.body;
    };
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t h = 0; h < grids.size(); ++h)
        if (own(grids[h]) == (pass == 0)) donor_order[g].push_back(int(h));
    own_grids[g] = std::size_t(std::count_if(grids.begin(), grids.end(), own));
  }
}

void Assembler::Impl::search_donors() {
  result.receivers.clear();
  result.fresh.clear();
  same_frame_donors.resize(grids.size() * grids.size());
  for (std::size_t g = 0; g < grids.size(); ++g)
    for (std::size_t h = 0; h < grids.size(); ++h)
      if (!same_bits(at.pose[g], at.pose[h])) same_frame_donors[g * grids.size() + h].clear();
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
      const Vec3 x = at.pose[g].apply(og.metrics0.centroid(i, j, k));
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
          r.partial_stencil = found->partial;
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
        if (found) {
          f.donor = found->donor;
          // Q^n and Q^{n-1} were where the grids stood then: the cell's centre at its grid's pose of that
          // time, in the donor grid's frame of that time (an interpolation at today's poses would be off
          // by the distance the grids moved: first order in the time step).
          const std::size_t h = std::size_t(found->donor.grid);
          for (std::size_t l = 0; l < 2; ++l) {
            f.level[l] = f.donor;
            if (l >= pose_history.size()) continue;
            const std::vector<RigidTransform>& then = pose_history[l];
            const Vec3 x0 = og.metrics0.centroid(i, j, k);
            const Vec3 p = same_bits(then[h], then[g]) ? x0 : inverse(then[h]).apply(then[g].apply(x0));
            if (const auto at_then = locators[h].locate(p, found->cell))
              f.level[l] = without_holes(int(h), {int(h), at_then->stencil.base, at_then->stencil.weights});
          }
        }
        result.fresh.push_back(f);
      }
      ++times.donor_searches;
    });
  }
  previous_donor = std::move(donors);
}

std::vector<std::vector<int>> superblock_members(std::span<const OversetGrid> grids) {
  int superblocks = 0;
  for (const OversetGrid& g : grids) {
    if (g.superblock < 0) throw std::invalid_argument("overset grid " + g.label + ": negative superblock");
    superblocks = std::max(superblocks, g.superblock + 1);
  }
  std::vector<std::vector<int>> sb(static_cast<std::size_t>(superblocks));
  for (std::size_t g = 0; g < grids.size(); ++g) {
    auto& members = sb[std::size_t(grids[g].superblock)];
    const OversetGrid& first = grids[std::size_t(members.empty() ? int(g) : members.front())];
    if (grids[g].body != first.body)
      throw std::invalid_argument("overset: the grids of one superblock move with different bodies (" +
                                  first.label + " and " + grids[g].label + ")");
    members.push_back(int(g));
  }
  return sb;
}

void check_bodies(std::span<const OversetGrid> grids, std::span<const ClosingSurface> closing,
                  const AssemblyOptions& options) {
  superblock_bodies(grids, superblock_members(grids), closing, options);
}

Assembler::Assembler(std::vector<OversetGrid> grids, std::vector<grid::BlockInterface> interfaces,
                     std::vector<ClosingSurface> closing, AssemblyOptions options)
    : m_impl(std::make_unique<Impl>()) {
  Impl& m = *m_impl;
  m.grids = std::move(grids);
  m.options = options;
  if (m.options.fringe_layers < 1) throw std::invalid_argument("overset: fringe_layers must be at least 1");
  m.sb_grids = superblock_members(m.grids);
  m.bodies = superblock_bodies(m.grids, m.sb_grids, closing, m.options);
  m.locators.reserve(m.grids.size());
  for (const OversetGrid& g : m.grids) m.locators.emplace_back(g);
  for (const OversetGrid& g : m.grids) {
    double smallest = 1e300, largest = 0.0;
    for_each_index(g.block0.cell_box(), [&](int i, int j, int k) {
      smallest = std::min(smallest, g.metrics0.volume(i, j, k));
      largest = std::max(largest, g.metrics0.volume(i, j, k));
    });
    m.smallest_volume.push_back(smallest);
    m.largest_volume.push_back(largest);
  }
  m.pair_search.resize(m.grids.size() * m.grids.size());
  m.neighbours = CellNeighbours(m.grids, interfaces);
  m.previous_donor.assign(m.grids.size(), {});
  m.order_donor_grids();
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
  if (!m.at.pose.empty()) {
    m.pose_history.insert(m.pose_history.begin(), m.at.pose);
    if (m.pose_history.size() > 2) m.pose_history.pop_back();
  }
  m.compute_boxes(poses);
  m.times.boxes += seconds_since(t0);

  t0 = Clock::now();
  std::vector<GhostedArray<int>> marks;
  for (const OversetGrid& og : m.grids) marks.emplace_back(og.cells(), grid::block_ghosts, 1, mark_field);
  cut_holes(m.grids, m.sb_grids, m.bodies, m.at, marks, mark_hole, m.hole_memory);
  mark_never_solving(m.grids, m.neighbours, m.options.fringe_layers, marks, &m.never_solving_kept);
  m.times.hole_cut += seconds_since(t0);

  t0 = Clock::now();
  if (m.options.minimise_overlap) m.minimise_overlap(marks);
  m.times.overlap += seconds_since(t0);

  t0 = Clock::now();
  m.result.iblank = fringe_iblank(m.grids, m.neighbours, m.options.fringe_layers, marks, &m.fringes_kept);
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
    if (!r.orphan && r.partial_stencil) ++st.partial_stencils;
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
