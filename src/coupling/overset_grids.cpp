// The overset grids of a flow case (coupling/overset_setup.hpp): kept apart from the Assembler's
// construction so that building and checking the grids needs no overset/ library code.

#include <numeric>
#include <stdexcept>

#include "coupling/frame_motion.hpp"
#include "coupling/overset_setup.hpp"
#include "flow/halo_plan.hpp"
#include "grid/derived_block.hpp"
#include "grid/metrics.hpp"
#include "parallel/block_distribution.hpp"

namespace freeflight::coupling {

std::vector<int> superblocks_of(std::size_t pieces, std::span<const grid::BlockInterface> piece_interfaces) {
  std::vector<std::size_t> root(pieces);
  std::iota(root.begin(), root.end(), std::size_t(0));
  auto find = [&](std::size_t a) {
    while (root[a] != a) a = root[a] = root[root[a]];
    return a;
  };
  for (const grid::BlockInterface& f : piece_interfaces) {
    if (f.block < 0 || f.donor < 0 || std::size_t(f.block) >= pieces || std::size_t(f.donor) >= pieces)
      throw std::invalid_argument("superblocks_of: an interface names a piece that does not exist");
    const std::size_t a = find(std::size_t(f.block)), b = find(std::size_t(f.donor));
    if (a != b) root[std::max(a, b)] = std::min(a, b);  // the lower piece stays the root
  }
  // Numbered in the order of their first piece.
  std::vector<int> number(pieces, -1), out(pieces, 0);
  int next = 0;
  for (std::size_t p = 0; p < pieces; ++p) {
    const std::size_t r = find(p);
    if (number[r] < 0) number[r] = next++;
    out[p] = number[r];
  }
  return out;
}

namespace {

overset::FacePatch patch_of(const flow::BoundaryRegion& r) { return {r.side, r.cells}; }

// Every piece's vertices with the neighbours' true vertices in its ghost layers: a vertex halo over all
// pieces, every one owned by this rank, so every copy is local.
void connect_vertices(std::vector<overset::OversetGrid>& out,
                      std::span<const grid::BlockInterface> piece_interfaces) {
  std::vector<std::array<int, 3>> cells;
  std::vector<std::int64_t> counts;
  for (const overset::OversetGrid& g : out) {
    cells.push_back(g.cells());
    counts.push_back(g.block0.cell_count());
  }
  const parallel::BlockDistribution all_here = parallel::distribute_blocks(counts, 1, 0);
  flow::BlockHalos halos(flow::build_halo_plan(flow::HaloKind::vertices, cells, piece_interfaces, all_here));
  std::vector<ArrayView<double>> views;
  for (overset::OversetGrid& g : out) views.push_back(g.block0.vertices().view());
  halos.exchange(views, flow::halo_tag_vertices);
}

}  // namespace

std::vector<overset::OversetGrid> make_overset_grids(const FlowConfig& cfg,
                                                     std::span<const grid::StructuredBlock> grids,
                                                     std::span<const grid::BlockPiece> pieces,
                                                     std::span<const grid::BlockInterface> piece_interfaces,
                                                     std::span<const std::string> names) {
  if (names.size() != pieces.size())
    throw std::invalid_argument("make_overset_grids: one name per piece expected");
  const std::vector<int> superblock = superblocks_of(pieces.size(), piece_interfaces);
  const std::vector<int> body_of = body_of_blocks(cfg.bodies, grids.size());
  std::vector<overset::OversetGrid> out;
  out.reserve(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const grid::BlockPiece& pc = pieces[p];
    const std::size_t b = std::size_t(pc.parent);
    const grid::StructuredBlock& parent = grids[b];
    overset::OversetGrid g;
    g.name = names[p];
    g.label = grid::describe(parent);
    g.superblock = superblock[p];
    g.body = body_of[b];
    if (g.body >= 0 && std::size_t(g.body) < cfg.overset.body_group.size())
      g.group = cfg.overset.body_group[std::size_t(g.body)];
    g.priority = b < cfg.overset.priority.size() ? cfg.overset.priority[b] : 0;
    g.block0 = grid::extract_cells(parent, pc.cells, names[p], int(p));
    g.block0.set_source(parent.source());
    for (const flow::BoundaryRegion& r : piece_boundaries(cfg.blocks[b], pc, parent.cells())) {
      switch (r.kind) {
        case flow::BcKind::tangent_wall:
          g.walls.push_back(patch_of(r));
          break;
        case flow::BcKind::overset:
          g.overlap.push_back(patch_of(r));
          break;
        default:
          g.physical.push_back(patch_of(r));
      }
    }
    out.push_back(std::move(g));
  }
  connect_vertices(out, piece_interfaces);
  for (overset::OversetGrid& g : out) g.metrics0 = grid::compute_metrics(g.block0);
  return out;
}

}  // namespace freeflight::coupling
