#include "overset/tri_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "grid/point_index.hpp"

namespace freeflight::overset {

namespace {

using Tri = std::array<std::uint32_t, 3>;

bool degenerate(const Tri& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

// Appends quad (p0, p1, p2, p3), counter-clockwise seen from the side its normal points to, as two
// triangles. Which diagonal is irrelevant for a planar quad; for a collapsed one (a polar axis) one of the
// two triangles keeps the area and the other is dropped once its two coincident vertices are welded.
void add_quad(std::vector<Tri>& tris, std::uint32_t p0, std::uint32_t p1, std::uint32_t p2,
              std::uint32_t p3) {
  tris.push_back({p0, p1, p2});
  tris.push_back({p0, p2, p3});
}

}  // namespace

void weld(TriSurface& s, double tolerance) {
  const std::size_t n = s.points.size();
  const std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> id(n, unset);
  std::vector<Vec3> merged;
  const grid::PointIndex index(s.points);
  std::vector<std::size_t> hits;
  // In point order, so the result does not depend on the tree: the first point of a cluster keeps its
  // coordinates and claims every unclaimed point within the tolerance.
  for (std::size_t i = 0; i < n; ++i) {
    if (id[i] != unset) continue;
    const auto m = std::uint32_t(merged.size());
    merged.push_back(s.points[i]);
    id[i] = m;
    hits.clear();
    index.within(s.points[i], tolerance, hits);
    for (std::size_t h : hits)
      if (id[h] == unset) id[h] = m;
  }
  std::vector<Tri> tris;
  tris.reserve(s.triangles.size());
  for (const Tri& t : s.triangles) {
    const Tri w{id[t[0]], id[t[1]], id[t[2]]};
    if (!degenerate(w)) tris.push_back(w);
  }
  s.points = std::move(merged);
  s.triangles = std::move(tris);
}

int orient_consistently(TriSurface& s) {
  // (low, high, triangle): the edges of every triangle, sorted so that the uses of an edge are adjacent.
  struct Use {
    std::uint32_t lo, hi, tri;
  };
  std::vector<Use> uses;
  uses.reserve(3 * s.triangles.size());
  for (std::uint32_t t = 0; t < s.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t p = s.triangles[t][std::size_t(e)], q = s.triangles[t][std::size_t((e + 1) % 3)];
      uses.push_back({std::min(p, q), std::max(p, q), t});
    }
  std::sort(uses.begin(), uses.end(), [](const Use& a, const Use& b) {
    return std::tie(a.lo, a.hi, a.tri) < std::tie(b.lo, b.hi, b.tri);
  });
  // Neighbours across the edges used by exactly two triangles (non-manifold edges do not propagate).
  std::vector<std::vector<std::pair<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>>>> next(
      s.triangles.size());
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    if (j - i == 2) {
      next[uses[i].tri].push_back({uses[i + 1].tri, {uses[i].lo, uses[i].hi}});
      next[uses[i + 1].tri].push_back({uses[i].tri, {uses[i].lo, uses[i].hi}});
    }
    i = j;
  }
  // +1: walks lo -> hi.
  auto walks = [&](std::uint32_t t, std::uint32_t lo, std::uint32_t hi) {
    const Tri& tri = s.triangles[t];
    for (int e = 0; e < 3; ++e)
      if (tri[std::size_t(e)] == lo && tri[std::size_t((e + 1) % 3)] == hi) return 1;
    return -1;
  };
  std::vector<char> done(s.triangles.size(), 0);
  std::vector<std::uint32_t> stack;
  int flipped = 0;
  for (std::uint32_t seed = 0; seed < s.triangles.size(); ++seed) {
    if (done[seed]) continue;
    done[seed] = 1;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      for (const auto& [u, edge] : next[t]) {
        const bool agree = walks(t, edge.first, edge.second) != walks(u, edge.first, edge.second);
        if (done[u]) {
          if (!agree)
            throw std::invalid_argument(
                "orient_consistently: the surface cannot be oriented (at the edge of points " +
                std::to_string(edge.first) + " and " + std::to_string(edge.second) + ")");
          continue;
        }
        if (!agree) {
          std::swap(s.triangles[u][1], s.triangles[u][2]);
          ++flipped;
        }
        done[u] = 1;
        stack.push_back(u);
      }
    }
  }
  return flipped;
}

TriSurface wall_surface(std::span<const OversetGrid* const> grids, double weld_tolerance) {
  TriSurface s;
  double min_edge = std::numeric_limits<double>::infinity();
  for (const OversetGrid* g : grids) {
    const grid::StructuredBlock& block = g->block0;
    const auto cells = block.cells();
    for (const FacePatch& patch : g->walls) {
      const int d = grid::side_dir(patch.side);
      const bool high = grid::side_is_high(patch.side);
      const int a = (d + 1) % 3, b = (d + 2) % 3;  // e_a x e_b = e_d (right-handed index directions)
      const int na = patch.cells.size(a), nb = patch.cells.size(b);
      if (na <= 0 || nb <= 0) continue;
      const auto base = std::uint32_t(s.points.size());
      for (int jb = 0; jb <= nb; ++jb)
        for (int ja = 0; ja <= na; ++ja) {
          std::array<int, 3> v{};
          v[d] = high ? cells[d] : 0;
          v[a] = patch.cells.lo[a] + ja;
          v[b] = patch.cells.lo[b] + jb;
          s.points.push_back(block.vertex(v[0], v[1], v[2]));
        }
      auto at = [&](int ja, int jb) { return base + std::uint32_t(jb * (na + 1) + ja); };
      for (int jb = 0; jb <= nb; ++jb)
        for (int ja = 0; ja <= na; ++ja) {
          const Vec3& p = s.points[at(ja, jb)];
          for (const std::uint32_t q :
               {ja < na ? at(ja + 1, jb) : at(ja, jb), jb < nb ? at(ja, jb + 1) : at(ja, jb)}) {
            const double e = norm(s.points[q] - p);
            if (e > 0.0) min_edge = std::min(min_edge, e);
          }
        }
      // The flow lies on the interior side of the face: +e_d on a low side, -e_d on a high one; the
      // normal points there (out of the solid).
      for (int jb = 0; jb < nb; ++jb)
        for (int ja = 0; ja < na; ++ja) {
          if (!high)
            add_quad(s.triangles, at(ja, jb), at(ja + 1, jb), at(ja + 1, jb + 1), at(ja, jb + 1));
          else
            add_quad(s.triangles, at(ja, jb), at(ja, jb + 1), at(ja + 1, jb + 1), at(ja + 1, jb));
        }
    }
  }
  if (s.points.empty()) return s;
  // Bit-identical points (seams, polar axes, block interfaces) always merge, even if every edge collapsed.
  weld(s, std::isfinite(min_edge) ? weld_tolerance * min_edge : 0.0);
  return s;
}

std::vector<std::vector<std::uint32_t>> boundary_loops(const TriSurface& s) {
  // Undirected edge -> (uses, the directed edge of the last use).
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<int, std::pair<std::uint32_t, std::uint32_t>>>
      edges;
  for (const Tri& t : s.triangles)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t p = t[std::size_t(e)], q = t[std::size_t((e + 1) % 3)];
      auto& entry = edges[{std::min(p, q), std::max(p, q)}];
      ++entry.first;
      entry.second = {p, q};
    }
  // Boundary edges in the direction their triangle walks them (the triangle on the left).
  std::multimap<std::uint32_t, std::uint32_t> next;
  for (const auto& [key, entry] : edges)
    if (entry.first == 1) next.emplace(entry.second.first, entry.second.second);
  std::vector<std::vector<std::uint32_t>> loops;
  while (!next.empty()) {
    std::vector<std::uint32_t> loop;
    const std::uint32_t start = next.begin()->first;
    std::uint32_t at = start;
    for (;;) {
      const auto it = next.find(at);
      if (it == next.end()) break;  // an open chain (a non-manifold surface): end the loop here
      loop.push_back(at);
      at = it->second;
      next.erase(it);
      if (at == start) break;
    }
    if (!loop.empty()) loops.push_back(std::move(loop));
  }
  return loops;
}

int cap_boundary_loops(TriSurface& s) {
  const auto loops = boundary_loops(s);
  for (const auto& loop : loops) {
    if (loop.size() < 3) continue;
    Vec3 c;
    for (std::uint32_t p : loop) c += s.points[p];
    c /= double(loop.size());
    const auto centre = std::uint32_t(s.points.size());
    s.points.push_back(c);
    // The surface walks each boundary edge p -> q; the cap must walk it q -> p for a consistent
    // orientation.
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::uint32_t p = loop[i], q = loop[(i + 1) % loop.size()];
      s.triangles.push_back({q, p, centre});
    }
  }
  return int(loops.size());
}

TriSurface sheet_surface(std::span<const Vec3> points, int ni, int nj) {
  if (ni < 1 || nj < 1 || std::size_t(ni) * std::size_t(nj) != points.size())
    throw std::invalid_argument("sheet_surface: " + std::to_string(points.size()) + " points for a " +
                                std::to_string(ni) + " x " + std::to_string(nj) + " sheet");
  TriSurface s;
  s.points.assign(points.begin(), points.end());
  auto at = [&](int i, int j) { return std::uint32_t(j * ni + i); };
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i + 1 < ni; ++i)
      add_quad(s.triangles, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return s;
}

void append(TriSurface& a, const TriSurface& b) {
  const auto shift = std::uint32_t(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (const Tri& t : b.triangles) a.triangles.push_back({t[0] + shift, t[1] + shift, t[2] + shift});
}

double enclosed_volume(const TriSurface& s) {
  if (s.points.empty()) return 0.0;
  // Relative to a point near the surface, so that far-from-origin bodies lose no digits.
  const Vec3 o = s.points[0];
  double six_v = 0.0;
  for (const Tri& t : s.triangles)
    six_v += dot(s.points[t[0]] - o, cross(s.points[t[1]] - o, s.points[t[2]] - o));
  return six_v / 6.0;
}

}  // namespace freeflight::overset
