#pragma once
// Cutting one block into pieces by hand, for the multi-block tests (test-local: the grid layer's own
// extractor is another helper's work). A piece is a box of the original cells seen through a proper
// orientation; its faces inside the original become block-to-block interfaces with the piece across,
// its faces on the original's boundary take the original's condition of that face.
#include <stdexcept>
#include <vector>

#include "flow/flow_block.hpp"
#include "flow/halo_plan.hpp"
#include "grid/block_interface.hpp"
#include "grid/index_transform.hpp"
#include "grid/structured_block.hpp"
#include "parallel/block_distribution.hpp"

namespace freeflight::flow::testing {

struct Piece {
  IndexBox cells;                    // original cells
  std::array<int, 3> axis{0, 1, 2};  // piece direction d runs along original direction axis[d]
  std::array<int, 3> sign{1, 1, 1};
};

// b = second(first(a)).
inline grid::IndexTransform then(const grid::IndexTransform& first, const grid::IndexTransform& second) {
  grid::IndexTransform c;
  for (int d = 0; d < 3; ++d) {
    c.axis[d] = second.axis[first.axis[d]];
    c.sign[d] = first.sign[d] * second.sign[first.axis[d]];
  }
  c.offset = second.vertex(first.vertex({0, 0, 0}));
  return c;
}

// Piece vertex index -> original vertex index.
inline grid::IndexTransform to_original(const Piece& p) {
  grid::IndexTransform t;
  t.axis = p.axis;
  t.sign = p.sign;
  for (int d = 0; d < 3; ++d)
    t.offset[p.axis[d]] = p.sign[d] > 0 ? p.cells.lo[p.axis[d]] : p.cells.hi[p.axis[d]];
  if (!t.proper()) throw std::invalid_argument("piece orientation is not proper");
  return t;
}

inline std::array<int, 3> piece_cells(const Piece& p) {
  std::array<int, 3> n{};
  for (int d = 0; d < 3; ++d) n[d] = p.cells.size(p.axis[d]);
  return n;
}

inline grid::StructuredBlock cut_grid(const grid::StructuredBlock& g, const Piece& p, int index) {
  const std::array<int, 3> n = piece_cells(p);
  const grid::IndexTransform t = to_original(p);
  grid::StructuredBlock b(g.name() + "_" + std::to_string(index), index, n, "test piece");
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        const auto o = t.vertex({i, j, k});
        b.set_vertex(i, j, k, g.vertex(o[0], o[1], o[2]));
      }
  grid::extrapolate_ghost_vertices(b);
  return b;
}

struct CutCase {
  std::vector<grid::StructuredBlock> grids;
  std::vector<std::vector<BoundaryRegion>> boundaries;
  std::vector<grid::BlockInterface> interfaces;
  std::vector<std::array<int, 3>> cells;
  std::vector<grid::IndexTransform> to_orig;
};

// `bc_of_side[s]`: the original's condition on side s (whole faces).
inline CutCase cut(const grid::StructuredBlock& g, const std::vector<Piece>& pieces,
                   const std::array<BcKind, 6>& bc_of_side) {
  CutCase c;
  const std::array<int, 3> on = g.cells();
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    c.grids.push_back(cut_grid(g, pieces[p], int(p)));
    c.cells.push_back(piece_cells(pieces[p]));
    c.to_orig.push_back(to_original(pieces[p]));
  }
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const std::array<int, 3> n = c.cells[p];
    std::vector<BoundaryRegion> bcs;
    for (int s = 0; s < 6; ++s) {
      const Side side = static_cast<Side>(s);
      const int d = grid::side_dir(side);
      const bool high = grid::side_is_high(side);
      // A cell of this face and the original cell just outside it.
      std::array<int, 3> inside{0, 0, 0};
      inside[d] = high ? n[d] - 1 : 0;
      std::array<int, 3> out = inside;
      out[d] += high ? 1 : -1;
      const std::array<int, 3> o = c.to_orig[p].cell(out);
      int od = -1;
      bool ohigh = false;
      for (int e = 0; e < 3; ++e) {
        if (o[e] < 0) od = e;
        if (o[e] >= on[e]) od = e, ohigh = true;
      }
      const IndexBox all{{0, 0, 0}, n};
      if (od >= 0) {
        bcs.push_back({bc_of_side[std::size_t(grid::side_of(od, ohigh))], side, all});
        continue;
      }
      std::size_t q = 0;
      while (q < pieces.size() && !pieces[q].cells.contains(o[0], o[1], o[2])) ++q;
      if (q == pieces.size()) throw std::logic_error("cut: no piece across");
      grid::BlockInterface f;
      f.block = int(p);
      f.donor = int(q);
      f.side = side;
      f.cells = all;
      f.to_donor = then(c.to_orig[p], c.to_orig[q].inverse());
      f.origin = "test cut";
      c.interfaces.push_back(f);
    }
    c.boundaries.push_back(bcs);
  }
  return c;
}

inline std::vector<std::int64_t> cell_counts(const CutCase& c) {
  std::vector<std::int64_t> n;
  for (const auto& m : c.cells) n.push_back(std::int64_t(m[0]) * m[1] * m[2]);
  return n;
}

// The blocks of `d.local`, set up with `w_init`, ghost vertices connected, and the W / dQ halos.
struct LocalRun {
  std::vector<FlowBlock> blocks;
  BlockHalos halos;
};
inline LocalRun set_up(const CutCase& c, const parallel::BlockDistribution& d, const Vec5& w_init,
                       double gamma, const GridMotion& motion = {}) {
  LocalRun r;
  for (std::size_t b : d.local) {
    FlowBlock fb;
    fb.grid = c.grids[b];
    fb.boundaries = c.boundaries[b];
    fb.motion = motion;
    initialise_block(fb, w_init, gamma);
    r.blocks.push_back(std::move(fb));
  }
  BlockHalos vertices(build_halo_plan(HaloKind::vertices, c.cells, c.interfaces, d));
  connect_ghost_vertices(r.blocks, vertices);
  r.halos = BlockHalos(build_halo_plan(HaloKind::cells, c.cells, c.interfaces, d));
  return r;
}

inline parallel::BlockDistribution one_rank(const CutCase& c) {
  return parallel::distribute_blocks(cell_counts(c), 1, 0);
}

}  // namespace freeflight::flow::testing
