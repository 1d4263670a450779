#include "case/face_coincidence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace freeflight::deck {

namespace {

struct OpenCell {
  Vec3 centre;
  double edge = 0.0;  // the shortest edge of the face
  int block = 0, face = 0, a = 0, b = 0;
};

// A bucket of a uniform spatial hash whose buckets are at least the largest match distance wide, so that
// every match of a cell lies in its own bucket or one of the 26 around it.
struct Bucket {
  std::int64_t x = 0, y = 0, z = 0;
  friend bool operator==(const Bucket&, const Bucket&) = default;
};
struct BucketHash {
  std::size_t operator()(const Bucket& k) const {
    std::uint64_t h = std::uint64_t(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= std::uint64_t(k.y) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= std::uint64_t(k.z) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return std::size_t(h);
  }
};

}  // namespace

std::array<Vec3, 4> face_vertices(const grid::StructuredBlock& g, flow::Side side, std::array<int, 3> c) {
  const int d = flow::side_dir(side);
  const int t1 = d == 0 ? 1 : 0, t2 = d == 2 ? 1 : 2;
  if (flow::side_is_high(side)) c[std::size_t(d)] += 1;  // the vertex plane on the high side
  std::array<int, 3> c1 = c, c2 = c, c3 = c;
  c1[std::size_t(t1)] += 1;
  c2[std::size_t(t1)] += 1;
  c2[std::size_t(t2)] += 1;
  c3[std::size_t(t2)] += 1;
  return {g.vertex(c[0], c[1], c[2]), g.vertex(c1[0], c1[1], c1[2]), g.vertex(c2[0], c2[1], c2[2]),
          g.vertex(c3[0], c3[1], c3[2])};
}

std::vector<std::vector<grid::BlockInterface>> coincident_open_cells(
    const std::vector<grid::StructuredBlock>& grids, const std::vector<std::array<OpenFace, 6>>& open,
    double tolerance) {
  std::vector<OpenCell> cells;
  double widest = 0.0;  // the largest match distance
  for (std::size_t blk = 0; blk < grids.size(); ++blk) {
    const std::array<int, 3> n = grids[blk].cells();
    for (int s = 0; s < 6; ++s) {
      const OpenFace& f = open[blk][std::size_t(s)];
      const int d = flow::side_dir(f.side);
      for (int b = 0; b < f.nb; ++b)
        for (int a = 0; a < f.na; ++a) {
          if (!f.open[std::size_t(b) * std::size_t(f.na) + std::size_t(a)]) continue;
          std::array<int, 3> c{};
          c[std::size_t(d)] = flow::side_is_high(f.side) ? n[std::size_t(d)] - 1 : 0;
          c[std::size_t(f.dirs[0])] = a;
          c[std::size_t(f.dirs[1])] = b;
          const std::array<Vec3, 4> v = face_vertices(grids[blk], f.side, c);
          double edge = norm(v[1] - v[0]);
          for (std::size_t e = 1; e < 4; ++e) edge = std::min(edge, norm(v[(e + 1) % 4] - v[e]));
          cells.push_back({(v[0] + v[1] + v[2] + v[3]) * 0.25, edge, int(blk), s, a, b});
          widest = std::max(widest, tolerance * edge);
        }
    }
  }
  // Degenerate faces only (no edge length anywhere): only exact coincidences count, any width does.
  const double width = widest > 0.0 ? widest : 1.0;
  auto bucket_of = [&](const Vec3& p) {
    return Bucket{std::int64_t(std::floor(p.x / width)), std::int64_t(std::floor(p.y / width)),
                  std::int64_t(std::floor(p.z / width))};
  };
  std::unordered_map<Bucket, std::vector<std::size_t>, BucketHash> buckets;
  for (std::size_t i = 0; i < cells.size(); ++i) buckets[bucket_of(cells[i].centre)].push_back(i);

  std::vector<std::vector<grid::BlockInterface>> joined(grids.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const OpenCell& c = cells[i];
    const Bucket k = bucket_of(c.centre);
    bool found = false;
    for (std::int64_t dx = -1; dx <= 1 && !found; ++dx)
      for (std::int64_t dy = -1; dy <= 1 && !found; ++dy)
        for (std::int64_t dz = -1; dz <= 1 && !found; ++dz) {
          const auto it = buckets.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == buckets.end()) continue;
          for (const std::size_t j : it->second)
            if (j != i && norm(cells[j].centre - c.centre) <= tolerance * std::min(c.edge, cells[j].edge)) {
              found = true;
              break;
            }
        }
    if (!found) continue;
    const OpenFace& f = open[std::size_t(c.block)][std::size_t(c.face)];
    grid::BlockInterface e;
    e.block = e.donor = c.block;
    e.side = f.side;
    e.cells = IndexBox{{0, 0, 0}, grids[std::size_t(c.block)].cells()};
    e.cells.lo[f.dirs[0]] = c.a;
    e.cells.hi[f.dirs[0]] = c.a + 1;
    e.cells.lo[f.dirs[1]] = c.b;
    e.cells.hi[f.dirs[1]] = c.b + 1;
    e.origin = "automatic";
    joined[std::size_t(c.block)].push_back(std::move(e));
  }
  return joined;
}

}  // namespace freeflight::deck
