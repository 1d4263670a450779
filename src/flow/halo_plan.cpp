#include "flow/halo_plan.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "grid/structured_block.hpp"

namespace freeflight::flow {

namespace {

using Index3 = std::array<int, 3>;

std::string one_based(const Index3& c) { return fmt::format("({}, {}, {})", c[0] + 1, c[1] + 1, c[2] + 1); }

// The ghosts of a receiver entry: layers 1..block_ghosts outside its side, over the patch's cells (or
// over the patch's vertices, one more per tangential direction).
IndexBox ghost_box(HaloKind kind, const grid::BlockInterface& f, const Index3& n) {
  const int d = grid::side_dir(f.side);
  const bool high = grid::side_is_high(f.side);
  const int extra = kind == HaloKind::vertices ? 1 : 0;
  IndexBox b = f.cells;
  for (int e = 0; e < 3; ++e)
    if (e != d) b.hi[e] += extra;
  // Cells outside a high side start at n_d, vertices at n_d + 1 (vertex n_d lies on the face).
  b.lo[d] = high ? n[d] + extra : -grid::block_ghosts;
  b.hi[d] = high ? n[d] + extra + grid::block_ghosts : 0;
  return b;
}

bool interior(HaloKind kind, const Index3& c, const Index3& n) {
  const int extra = kind == HaloKind::vertices ? 1 : 0;
  for (int e = 0; e < 3; ++e)
    if (c[e] < 0 || c[e] >= n[e] + extra) return false;
  return true;
}

Index3 map(HaloKind kind, const grid::BlockInterface& f, const Index3& c) {
  return kind == HaloKind::vertices ? f.to_donor.vertex(c) : f.to_donor.cell(c);
}

struct Resolved {
  int block = 0;
  Index3 at{0, 0, 0};
  Vec3 shift{};
};

class Resolver {
 public:
  Resolver(HaloKind kind, std::span<const Index3> cells, std::span<const grid::BlockInterface> faces)
      : m_kind(kind), m_cells(cells), m_faces(faces), m_by_block(cells.size()) {
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const grid::BlockInterface& f = faces[i];
      if (f.block < 0 || std::size_t(f.block) >= cells.size() || f.donor < 0 ||
          std::size_t(f.donor) >= cells.size())
        throw std::invalid_argument(
            fmt::format("interface {} ({}): block {} or donor {} is not among the {} blocks", i + 1, f.origin,
                        f.block + 1, f.donor + 1, cells.size()));
      if (!f.to_donor.proper())
        throw std::invalid_argument(fmt::format(
            "interface {} ({}): block {} to block {}: the index transform is not a proper orientation", i + 1,
            f.origin, f.block + 1, f.donor + 1));
      m_by_block[std::size_t(f.block)].push_back(i);
      m_boxes.push_back(ghost_box(kind, f, cells[std::size_t(f.block)]));
    }
  }

  const IndexBox& box(std::size_t face) const { return m_boxes[face]; }

  // The interior cell (vertex) that ghost `c` of entry `face`'s receiver takes its value from.
  Resolved resolve(std::size_t face, const Index3& c) const {
    const grid::BlockInterface& f0 = m_faces[face];
    Resolved r{f0.donor, map(m_kind, f0, c), f0.translation};
    const char* what = m_kind == HaloKind::vertices ? "vertex" : "cell";
    for (int hop = 0; hop < max_hops; ++hop) {
      if (interior(m_kind, r.at, m_cells[std::size_t(r.block)])) return r;
      const grid::BlockInterface* next = nullptr;
      for (std::size_t g : m_by_block[std::size_t(r.block)])
        if (m_boxes[g].contains(r.at[0], r.at[1], r.at[2])) {
          next = &m_faces[g];
          break;
        }
      if (next == nullptr)
        throw std::invalid_argument(fmt::format(
            "interface {} ({}): ghost {} {} of block {} lies in block {} at {} {}, outside that block's "
            "interior and on none of its interfaces (a physical boundary's ghost or nothing): the donor is "
            "thinner than the {} ghost layers",
            face + 1, f0.origin, what, one_based(c), f0.block + 1, r.block + 1, what, one_based(r.at),
            grid::block_ghosts));
      r.at = map(m_kind, *next, r.at);
      r.block = next->donor;
      r.shift += next->translation;
    }
    throw std::invalid_argument(fmt::format(
        "interface {} ({}): ghost {} {} of block {} does not reach an interior {} within {} interfaces (a "
        "cycle of interfaces)",
        face + 1, f0.origin, what, one_based(c), f0.block + 1, what, max_hops));
  }

 private:
  static constexpr int max_hops = 8;
  HaloKind m_kind;
  std::span<const Index3> m_cells;
  std::span<const grid::BlockInterface> m_faces;
  std::vector<std::vector<std::size_t>> m_by_block;
  std::vector<IndexBox> m_boxes;
};

ArrayLayout layout_of(HaloKind kind, const Index3& n) {
  if (kind == HaloKind::vertices) return {{n[0] + 1, n[1] + 1, n[2] + 1}, grid::block_ghosts, 3};
  return {n, grid::block_ghosts, 5};
}

}  // namespace

std::size_t HaloPlan::ghosts() const {
  std::size_t n = local.size();
  for (const HaloPeer& p : peers) n += p.recv.size();
  return n;
}

HaloPlan build_halo_plan(HaloKind kind, std::span<const Index3> cells,
                         std::span<const grid::BlockInterface> interfaces,
                         const parallel::BlockDistribution& dist) {
  if (dist.blocks() != cells.size())
    throw std::invalid_argument(fmt::format("build_halo_plan: {} block sizes for a distribution of {} blocks",
                                            cells.size(), dist.blocks()));
  const Resolver resolver(kind, cells, interfaces);
  std::vector<int> local_of(cells.size(), -1);
  for (std::size_t i = 0; i < dist.local.size(); ++i) local_of[dist.local[i]] = int(i);
  std::vector<int> peer_of(std::size_t(dist.ranks), -1);

  HaloPlan plan;
  plan.kind = kind;
  plan.ranks = dist.ranks;
  plan.local_blocks = dist.local.size();
  auto peer = [&](int r) -> HaloPeer& {
    if (peer_of[std::size_t(r)] < 0) {
      peer_of[std::size_t(r)] = int(plan.peers.size());
      plan.peers.push_back(HaloPeer{r, {}, {}, {}});
    }
    return plan.peers[std::size_t(peer_of[std::size_t(r)])];
  };
  for (std::size_t fi = 0; fi < interfaces.size(); ++fi) {
    const grid::BlockInterface& f = interfaces[fi];
    const int recv_owner = dist.owner[std::size_t(f.block)];
    const ArrayLayout rl = layout_of(kind, cells[std::size_t(f.block)]);
    for_each_index(resolver.box(fi), [&](int i, int j, int k) {
      const Index3 g{i, j, k};
      const Resolved src = resolver.resolve(fi, g);
      const int donor_owner = dist.owner[std::size_t(src.block)];
      if (recv_owner != dist.rank && donor_owner != dist.rank) return;
      const HaloPoint to{std::uint32_t(local_of[std::size_t(f.block)]), rl.offset(i, j, k)};
      const ArrayLayout dl = layout_of(kind, cells[std::size_t(src.block)]);
      const HaloPoint from{std::uint32_t(local_of[std::size_t(src.block)]),
                           dl.offset(src.at[0], src.at[1], src.at[2])};
      if (recv_owner == dist.rank && donor_owner == dist.rank) {
        plan.local.push_back({to, from, src.shift});
      } else if (recv_owner == dist.rank) {
        HaloPeer& p = peer(donor_owner);
        p.recv.push_back(to);
        p.recv_shift.push_back(src.shift);
      } else {
        peer(recv_owner).send.push_back(from);
      }
    });
  }
  // Peers in increasing rank, whatever order the traffic first named them in.
  std::sort(plan.peers.begin(), plan.peers.end(),
            [](const HaloPeer& a, const HaloPeer& b) { return a.rank < b.rank; });
  return plan;
}

std::vector<grid::BlockInterface> periodic_interfaces(int block, const std::array<int, 3>& cells, int dir,
                                                      const Vec3& period) {
  std::vector<grid::BlockInterface> out(2);
  for (int high = 0; high < 2; ++high) {
    grid::BlockInterface& f = out[std::size_t(high)];
    f.block = f.donor = block;
    f.side = grid::side_of(dir, high == 1);
    f.cells = {{0, 0, 0}, cells};
    f.to_donor.offset[dir] = high ? -cells[dir] : cells[dir];
    f.translation = high ? period : -1.0 * period;
    f.origin = "periodic";
  }
  return out;
}

std::vector<grid::BlockInterface> periodic_in_every_direction(int block, const grid::StructuredBlock& grid) {
  std::vector<grid::BlockInterface> out;
  const std::array<int, 3> cells = grid.cells();
  for (int d = 0; d < 3; ++d) {
    std::array<int, 3> top{0, 0, 0};
    top[d] = cells[d];
    const Vec3 period = grid.vertex(top[0], top[1], top[2]) - grid.vertex(0, 0, 0);
    for (const grid::BlockInterface& f : periodic_interfaces(block, cells, d, period)) out.push_back(f);
  }
  return out;
}

BlockHalos::BlockHalos(HaloPlan plan) : m_plan(std::move(plan)) {
  for (const HaloPeer& p : m_plan.peers) m_messages.push_back({p.rank, {}, {}});
}

namespace {
void check_arrays(const HaloPlan& plan, std::span<const ArrayView<double>> arrays) {
  if (plan.local.empty() && plan.peers.empty()) return;  // nothing to fill (an empty plan fits any blocks)
  if (arrays.size() != plan.local_blocks)
    throw std::logic_error(
        fmt::format("BlockHalos: {} arrays for a plan of {} local blocks", arrays.size(), plan.local_blocks));
}
}  // namespace

void BlockHalos::start(std::span<const ArrayView<double>> arrays, int tag) {
  check_arrays(m_plan, arrays);
  if (arrays.empty() || (m_plan.local.empty() && m_plan.peers.empty())) return;
  const int nc = arrays[0].layout.ncomp;
  const bool shifted = m_plan.kind == HaloKind::vertices;
  for (std::size_t q = 0; q < m_plan.peers.size(); ++q) {
    const HaloPeer& p = m_plan.peers[q];
    parallel::HaloMessage& m = m_messages[q];
    m.send.resize(p.send.size() * std::size_t(nc));
    m.recv.resize(p.recv.size() * std::size_t(nc));
    std::size_t o = 0;
    for (const HaloPoint& s : p.send) {
      const ArrayView<double>& a = arrays[s.block];
      for (int c = 0; c < nc; ++c) m.send[o++] = a.data[s.at + c * a.layout.stride_comp()];
    }
  }
  m_exchange.post(m_messages, tag);
  for (const HaloCopy& h : m_plan.local) {
    const ArrayView<double>& to = arrays[h.to.block];
    const ArrayView<double>& from = arrays[h.from.block];
    for (int c = 0; c < nc; ++c) {
      double v = from.data[h.from.at + c * from.layout.stride_comp()];
      if (shifted && c < 3) v += h.shift[c];
      to.data[h.to.at + c * to.layout.stride_comp()] = v;
    }
  }
}

void BlockHalos::finish(std::span<const ArrayView<double>> arrays) {
  check_arrays(m_plan, arrays);
  m_exchange.finish();
  if (arrays.empty() || m_plan.peers.empty()) return;
  const int nc = arrays[0].layout.ncomp;
  const bool shifted = m_plan.kind == HaloKind::vertices;
  for (std::size_t q = 0; q < m_plan.peers.size(); ++q) {
    const HaloPeer& p = m_plan.peers[q];
    const parallel::HaloMessage& m = m_messages[q];
    std::size_t o = 0;
    for (std::size_t e = 0; e < p.recv.size(); ++e) {
      const ArrayView<double>& a = arrays[p.recv[e].block];
      for (int c = 0; c < nc; ++c) {
        double v = m.recv[o++];
        if (shifted && c < 3) v += p.recv_shift[e][c];
        a.data[p.recv[e].at + c * a.layout.stride_comp()] = v;
      }
    }
  }
}

}  // namespace freeflight::flow
