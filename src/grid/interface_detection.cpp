#include "grid/interface_detection.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include "grid/point_index.hpp"

namespace freeflight::grid {

namespace {

using Index3 = std::array<int, 3>;

constexpr Index3 unit(int d) { return {d == 0 ? 1 : 0, d == 1 ? 1 : 0, d == 2 ? 1 : 0}; }
Index3 add(Index3 a, const Index3& b) {
  for (int d = 0; d < 3; ++d) a[d] += b[d];
  return a;
}

// The two directions along a face of direction d, in cyclic order (t0 x t1 points along +d).
constexpr int tangent0(int d) { return (d + 1) % 3; }
constexpr int tangent1(int d) { return (d + 2) % 3; }

// Face cells are numbered c[t0] + n[t0] * c[t1].
std::size_t face_cell_number(const Index3& n, int d, const Index3& c) {
  return std::size_t(c[tangent0(d)]) + std::size_t(n[tangent0(d)]) * std::size_t(c[tangent1(d)]);
}
std::size_t face_cell_count(const Index3& n, int d) { return std::size_t(n[tangent0(d)]) * n[tangent1(d)]; }

// Index of the face plane (vertices) and of the boundary layer (cells) of a side.
int face_plane(const Index3& n, Side s) { return side_is_high(s) ? n[side_dir(s)] : 0; }
int boundary_layer(const Index3& n, Side s) { return side_is_high(s) ? n[side_dir(s)] - 1 : 0; }

// The four corners of the face cell of `c` on side s, counterclockwise in (t0, t1).
std::array<Index3, 4> face_corners(const Index3& n, Side s, Index3 c) {
  const int d = side_dir(s);
  c[d] = face_plane(n, s);
  const Index3 e0 = unit(tangent0(d)), e1 = unit(tangent1(d));
  return {c, add(c, e0), add(add(c, e0), e1), add(c, e1)};
}

// A face cell of positive area (a face collapsed to a line or a point has none).
bool has_area(const StructuredBlock& b, const std::array<Index3, 4>& v) {
  const auto x = [&](int m) { return b.vertex(v[m][0], v[m][1], v[m][2]); };
  const Vec3 d1 = x(2) - x(0), d2 = x(3) - x(1);
  const double area2 = norm2(cross(d1, d2));
  // Round-off of a cross product of two vectors of length L is ~1e-16 L^2; 1e-24 L^4 for its square.
  return area2 > 1e-24 * std::max(norm2(d1), norm2(d2)) * std::max(norm2(d1), norm2(d2));
}

struct FaceCell {
  int block = 0;
  Side side = Side::imin;
  Index3 cell{};  // the interior cell next to the face (component along the side's direction: the layer)
  auto key() const { return std::make_tuple(block, static_cast<int>(side), cell[2], cell[1], cell[0]); }
};

// A face-cell pair joined by `to_b`, ordered so that a.key() < b.key().
struct CellPair {
  FaceCell a, b;
  IndexTransform to_b;
};
auto transform_key(const IndexTransform& t) { return std::make_tuple(t.axis, t.sign, t.offset); }

struct FaceVertex {
  int block = 0;
  Side side = Side::imin;
  Index3 v{};
};

// Face-cell usability per block and side: available (masks) and of positive area.
using Usable = std::vector<std::array<std::vector<char>, 6>>;

Usable usable_face_cells(std::span<const StructuredBlock> blocks, const FaceMasks* masks) {
  Usable u(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Index3 n = blocks[b].cells();
    for (int s = 0; s < 6; ++s) {
      const Side side = static_cast<Side>(s);
      const int d = side_dir(side);
      auto& flags = u[b][s];
      flags.assign(face_cell_count(n, d), 0);
      IndexBox layer = blocks[b].cell_box();
      layer.lo[d] = boundary_layer(n, side);
      layer.hi[d] = layer.lo[d] + 1;
      for_each_index(layer, [&](int i, int j, int k) {
        const Index3 c{i, j, k};
        const bool free = masks == nullptr || masks->available(int(b), side, c);
        flags[face_cell_number(n, d, c)] = free && has_area(blocks[b], face_corners(n, side, c));
      });
    }
  }
  return u;
}

// Splits the cells of one group (one receiver face, one donor face, one transform) into rectangles:
// the first free cell in (t1, t0) order grows along t0 as far as it can, then along t1 while whole rows
// fit.
std::vector<IndexBox> rectangles(const Index3& n, Side side, const std::vector<Index3>& cells) {
  const int d = side_dir(side), t0 = tangent0(d), t1 = tangent1(d);
  std::vector<char> member(face_cell_count(n, d), 0);
  for (const auto& c : cells) member[face_cell_number(n, d, c)] = 1;
  auto at = [&](int p, int q) -> char& { return member[std::size_t(p) + std::size_t(n[t0]) * q]; };
  std::vector<IndexBox> out;
  for (int q = 0; q < n[t1]; ++q)
    for (int p = 0; p < n[t0]; ++p) {
      if (!at(p, q)) continue;
      int p2 = p;
      while (p2 < n[t0] && at(p2, q)) ++p2;
      int q2 = q + 1;
      while (q2 < n[t1] && std::all_of(&at(p, q2), &at(p, q2) + (p2 - p), [](char m) { return m != 0; }))
        ++q2;
      for (int qq = q; qq < q2; ++qq)
        for (int pp = p; pp < p2; ++pp) at(pp, qq) = 0;
      IndexBox r;
      r.lo[d] = boundary_layer(n, side);
      r.hi[d] = r.lo[d] + 1;
      r.lo[t0] = p;
      r.hi[t0] = p2;
      r.lo[t1] = q;
      r.hi[t1] = q2;
      out.push_back(r);
    }
  return out;
}

}  // namespace

// Edges shorter than 1e-10 of the longest at v are collapsed (1e-20 in squares).
double coincidence_tolerance(const StructuredBlock& b, const std::array<int, 3>& v,
                             double relative_tolerance) {
  const std::array<int, 3> n = b.vertex_counts();
  const Vec3 x = b.vertex(v[0], v[1], v[2]);
  std::array<double, 6> l2{};
  int count = 0;
  for (int d = 0; d < 3; ++d)
    for (int step : {-1, 1}) {
      std::array<int, 3> w = v;
      w[d] += step;
      if (w[d] >= 0 && w[d] < n[d]) l2[std::size_t(count++)] = norm2(b.vertex(w[0], w[1], w[2]) - x);
    }
  const double longest2 = *std::max_element(l2.begin(), l2.begin() + count);
  double h2 = longest2;
  for (int m = 0; m < count; ++m)
    if (l2[std::size_t(m)] > 1e-20 * longest2) h2 = std::min(h2, l2[std::size_t(m)]);
  return relative_tolerance * std::sqrt(h2);
}

FaceMasks::FaceMasks(std::span<const std::array<int, 3>> block_cells)
    : m_cells(block_cells.begin(), block_cells.end()), m_excluded(block_cells.size()) {
  for (std::size_t b = 0; b < m_cells.size(); ++b)
    for (int s = 0; s < 6; ++s) m_excluded[b][s].assign(face_cell_count(m_cells[b], s / 2), 0);
}

void FaceMasks::exclude(int block, Side side, const IndexBox& cells) {
  const Index3& n = m_cells.at(std::size_t(block));
  const int d = side_dir(side);
  IndexBox box;
  for (int e = 0; e < 3; ++e) {
    box.lo[e] = std::max(cells.lo[e], 0);
    box.hi[e] = std::min(cells.hi[e], n[e]);
  }
  box.lo[d] = 0;
  box.hi[d] = 1;
  auto& flags = m_excluded[std::size_t(block)][static_cast<int>(side)];
  for_each_index(box, [&](int i, int j, int k) { flags[face_cell_number(n, d, {i, j, k})] = 1; });
}

bool FaceMasks::available(int block, Side side, const std::array<int, 3>& cell) const {
  const Index3& n = m_cells.at(std::size_t(block));
  return !m_excluded[std::size_t(block)][static_cast<int>(side)][face_cell_number(n, side_dir(side), cell)];
}

std::vector<BlockInterface> find_interfaces(std::span<const StructuredBlock> blocks, const FaceMasks* masks,
                                            double relative_tolerance) {
  if (!(relative_tolerance >= 0.0))
    throw std::invalid_argument("find_interfaces: the relative tolerance must not be negative");
  const Usable usable = usable_face_cells(blocks, masks);
  auto usable_cell = [&](const FaceCell& f) {
    const Index3 n = blocks[std::size_t(f.block)].cells();
    return usable[std::size_t(f.block)][static_cast<int>(f.side)]
                 [face_cell_number(n, side_dir(f.side), f.cell)] != 0;
  };

  // Every corner of a usable face cell, once per face it lies on.
  std::vector<FaceVertex> tags;
  std::vector<Vec3> points;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Index3 n = blocks[b].cells();
    const Index3 nv = blocks[b].vertex_counts();
    for (int s = 0; s < 6; ++s) {
      const Side side = static_cast<Side>(s);
      const int d = side_dir(side), t0 = tangent0(d), t1 = tangent1(d);
      std::vector<char> corner(static_cast<std::size_t>(nv[t0]) * nv[t1], 0);
      IndexBox layer = blocks[b].cell_box();
      layer.lo[d] = boundary_layer(n, side);
      layer.hi[d] = layer.lo[d] + 1;
      for_each_index(layer, [&](int i, int j, int k) {
        if (!usable[b][s][face_cell_number(n, d, {i, j, k})]) return;
        for (const Index3& v : face_corners(n, side, {i, j, k}))
          corner[std::size_t(v[t0]) + std::size_t(nv[t0]) * v[t1]] = 1;
      });
      for (int q = 0; q < nv[t1]; ++q)
        for (int p = 0; p < nv[t0]; ++p) {
          if (!corner[std::size_t(p) + std::size_t(nv[t0]) * q]) continue;
          Index3 v;
          v[d] = face_plane(n, side);
          v[t0] = p;
          v[t1] = q;
          tags.push_back({int(b), side, v});
          points.push_back(blocks[b].vertex(v[0], v[1], v[2]));
        }
    }
  }
  const PointIndex index(std::move(points));
  const std::vector<IndexTransform> orientations = proper_orientations();

  // Every face-cell pair whose four corners coincide under a proper transform, found from the receiver
  // side's first corner; each pair is kept once, from its lower face cell.
  std::vector<CellPair> pairs;
  std::vector<std::size_t> hits;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const StructuredBlock& rb = blocks[b];
    const Index3 n = rb.cells();
    for (int s = 0; s < 6; ++s) {
      const Side side = static_cast<Side>(s);
      const int d = side_dir(side);
      const int out = side_is_high(side) ? 1 : -1;
      IndexBox layer = rb.cell_box();
      layer.lo[d] = boundary_layer(n, side);
      layer.hi[d] = layer.lo[d] + 1;
      for_each_index(layer, [&](int i, int j, int k) {
        const FaceCell a{int(b), side, {i, j, k}};
        if (!usable_cell(a)) return;
        const auto r = face_corners(n, side, a.cell);
        std::array<Vec3, 4> xr;
        std::array<double, 4> tr;
        for (int m = 0; m < 4; ++m) {
          xr[m] = rb.vertex(r[m][0], r[m][1], r[m][2]);
          tr[m] = coincidence_tolerance(rb, r[m], relative_tolerance);
        }
        hits.clear();
        index.within(xr[0], tr[0], hits);
        for (std::size_t h : hits) {
          const FaceVertex& w = tags[h];
          const StructuredBlock& db = blocks[std::size_t(w.block)];
          const int dg = side_dir(w.side);
          // Out of the receiver is into the donor: +dg from a low donor side, -dg from a high one.
          const int normal_sign = out * (side_is_high(w.side) ? -1 : 1);
          const Index3 nv = db.vertex_counts();
          for (IndexTransform t : orientations) {
            if (t.axis[d] != dg || t.sign[d] != normal_sign) continue;
            for (int e = 0; e < 3; ++e) t.offset[t.axis[e]] = w.v[t.axis[e]] - t.sign[e] * r[0][e];
            bool match = true;
            Index3 lo = w.v;
            for (int m = 1; m < 4 && match; ++m) {
              const Index3 g = t.vertex(r[m]);
              for (int e = 0; e < 3; ++e) {
                if (g[e] < 0 || g[e] >= nv[e]) match = false;
                lo[e] = std::min(lo[e], g[e]);
              }
              if (!match) break;
              const double dist = std::sqrt(norm2(db.vertex(g[0], g[1], g[2]) - xr[m]));
              match = dist <= std::min(tr[m], coincidence_tolerance(db, g, relative_tolerance));
            }
            if (!match) continue;
            lo[dg] = boundary_layer(db.cells(), w.side);
            const FaceCell c{w.block, w.side, lo};
            if (!(a.key() < c.key()) || !usable_cell(c)) continue;  // itself, or kept from c's side
            pairs.push_back({a, c, t});
          }
        }
      });
    }
  }

  // One partner per face cell: the first pair in (a, b, transform) order wins.
  std::sort(pairs.begin(), pairs.end(), [](const CellPair& p, const CellPair& q) {
    return std::make_tuple(p.a.key(), p.b.key(), transform_key(p.to_b)) <
           std::make_tuple(q.a.key(), q.b.key(), transform_key(q.to_b));
  });
  std::vector<std::array<std::vector<char>, 6>> taken(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (int s = 0; s < 6; ++s) taken[b][s].assign(face_cell_count(blocks[b].cells(), s / 2), 0);
  auto take = [&](const FaceCell& f) -> char& {
    return taken[std::size_t(f.block)][static_cast<int>(f.side)]
                [face_cell_number(blocks[std::size_t(f.block)].cells(), side_dir(f.side), f.cell)];
  };
  using GroupKey = std::tuple<int, int, int, int, std::array<int, 3>, std::array<int, 3>, std::array<int, 3>>;
  std::map<GroupKey, std::vector<Index3>> groups;
  for (const CellPair& p : pairs) {
    if (take(p.a) || take(p.b)) continue;
    take(p.a) = take(p.b) = 1;
    groups[{p.a.block, static_cast<int>(p.a.side), p.b.block, static_cast<int>(p.b.side), p.to_b.axis,
            p.to_b.sign, p.to_b.offset}]
        .push_back(p.a.cell);
  }

  std::vector<BlockInterface> out;
  for (const auto& [key, cells] : groups) {
    const auto& [block, side, donor, donor_side_, axis, sign, offset] = key;
    (void)donor_side_;
    for (const IndexBox& r : rectangles(blocks[std::size_t(block)].cells(), static_cast<Side>(side), cells)) {
      BlockInterface f;
      f.block = block;
      f.side = static_cast<Side>(side);
      f.cells = r;
      f.donor = donor;
      f.to_donor = IndexTransform{axis, sign, offset};
      f.origin = "automatic";
      out.push_back(f);
      out.push_back(reversed(f));
    }
  }
  std::sort(out.begin(), out.end(), [](const BlockInterface& p, const BlockInterface& q) {
    return std::make_tuple(p.block, static_cast<int>(p.side), p.cells.lo[2], p.cells.lo[1], p.cells.lo[0],
                           p.donor) < std::make_tuple(q.block, static_cast<int>(q.side), q.cells.lo[2],
                                                      q.cells.lo[1], q.cells.lo[0], q.donor);
  });
  return out;
}

}  // namespace freeflight::grid
