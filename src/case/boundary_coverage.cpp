#include "case/boundary_coverage.hpp"

#include <fmt/format.h>

namespace freeflight::deck {

namespace {

constexpr char index_name(int d) { return "ijk"[d]; }

// Coverage of one face: how many regions cover each cell and the first two that do.
struct FaceCount {
  int na = 0, nb = 0;
  std::vector<int> count;
  std::vector<std::size_t> first, second;
  std::size_t at(int a, int b) const { return std::size_t(b) * std::size_t(na) + std::size_t(a); }
};

FaceCount count_face(const std::array<int, 3>& cells, const std::vector<flow::BoundaryRegion>& regions,
                     flow::Side side, const std::array<int, 2>& dirs) {
  FaceCount f;
  f.na = cells[dirs[0]];
  f.nb = cells[dirs[1]];
  const std::size_t n = std::size_t(f.na) * std::size_t(f.nb);
  f.count.assign(n, 0);
  f.first.assign(n, 0);
  f.second.assign(n, 0);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (regions[r].side != side) continue;
    const IndexBox& box = regions[r].cells;
    for (int b = box.lo[dirs[1]]; b < box.hi[dirs[1]]; ++b)
      for (int a = box.lo[dirs[0]]; a < box.hi[dirs[0]]; ++a) {
        const std::size_t c = f.at(a, b);
        if (f.count[c] == 0) f.first[c] = r;
        if (f.count[c] == 1) f.second[c] = r;
        ++f.count[c];
      }
  }
  return f;
}

// The rectangle of uncovered cells grown from (a0, b0): along a while open, then along b while the
// whole row is.
void grow_uncovered(const FaceCount& f, int a0, int b0, CoverageProblem& p) {
  int a1 = a0;
  while (a1 + 1 < f.na && f.count[f.at(a1 + 1, b0)] == 0) ++a1;
  int b1 = b0;
  auto row_open = [&](int b) {
    for (int a = a0; a <= a1; ++a)
      if (f.count[f.at(a, b)] != 0) return false;
    return true;
  };
  while (b1 + 1 < f.nb && row_open(b1 + 1)) ++b1;
  p.lo = {a0 + 1, b0 + 1};
  p.hi = {a1 + 1, b1 + 1};
}

}  // namespace

std::optional<CoverageProblem> find_coverage_problem(const std::array<int, 3>& cells,
                                                     const std::vector<flow::BoundaryRegion>& regions) {
  std::optional<CoverageProblem> twice;
  for (int s = 0; s < 6; ++s) {
    const auto side = static_cast<flow::Side>(s);
    const int d = flow::side_dir(side);
    const std::array<int, 2> dirs{d == 0 ? 1 : 0, d == 2 ? 1 : 2};
    const FaceCount f = count_face(cells, regions, side, dirs);
    for (int b = 0; b < f.nb; ++b)
      for (int a = 0; a < f.na; ++a) {
        const std::size_t c = f.at(a, b);
        if (f.count[c] == 0) {
          CoverageProblem p;
          p.kind = CoverageProblem::Kind::uncovered;
          p.side = side;
          p.dirs = dirs;
          grow_uncovered(f, a, b, p);
          return p;
        }
        if (f.count[c] > 1 && !twice) {
          // Every cell both regions cover is covered at least twice: report their common rectangle.
          CoverageProblem p;
          p.kind = CoverageProblem::Kind::covered_twice;
          p.side = side;
          p.dirs = dirs;
          p.first = f.first[c];
          p.second = f.second[c];
          const IndexBox& r1 = regions[p.first].cells;
          const IndexBox& r2 = regions[p.second].cells;
          for (int e = 0; e < 2; ++e) {
            p.lo[e] = std::max(r1.lo[dirs[e]], r2.lo[dirs[e]]) + 1;
            p.hi[e] = std::min(r1.hi[dirs[e]], r2.hi[dirs[e]]);
          }
          twice = p;
        }
      }
  }
  return twice;
}

std::string describe(const CoverageProblem& p, const std::array<int, 3>& cells,
                     const std::vector<std::string>& where) {
  const int d = flow::side_dir(p.side);
  const int at = flow::side_is_high(p.side) ? cells[d] : 1;
  std::string s =
      fmt::format("face {} ({} = {}): cells {} {}..{}, {} {}..{}", flow::to_string(p.side), index_name(d), at,
                  index_name(p.dirs[0]), p.lo[0], p.hi[0], index_name(p.dirs[1]), p.lo[1], p.hi[1]);
  if (p.kind == CoverageProblem::Kind::uncovered) return s + " have no boundary condition";
  auto loc = [&](std::size_t r) { return r < where.size() ? fmt::format(" ({})", where[r]) : std::string(); };
  return s + fmt::format(" are covered twice: by regions {}{} and {}{}", p.first + 1, loc(p.first),
                         p.second + 1, loc(p.second));
}

}  // namespace freeflight::deck
