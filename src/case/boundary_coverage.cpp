#include "case/boundary_coverage.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace freeflight::deck {

namespace {

constexpr char index_name(int d) { return "ijk"[d]; }

constexpr std::array<int, 2> face_dirs(flow::Side side) {
  const int d = flow::side_dir(side);
  return {d == 0 ? 1 : 0, d == 2 ? 1 : 2};
}

// Coverage of one face: how many items cover each cell and the first two that do.
struct FaceCount {
  int na = 0, nb = 0;
  std::vector<int> count;
  std::vector<CoverItem> first, second;
  std::size_t at(int a, int b) const { return std::size_t(b) * std::size_t(na) + std::size_t(a); }
};

FaceCount count_face(const std::array<int, 3>& cells, const std::vector<flow::BoundaryRegion>& regions,
                     const std::vector<grid::BlockInterface>& interfaces, flow::Side side,
                     const std::array<int, 2>& dirs) {
  FaceCount f;
  f.na = cells[dirs[0]];
  f.nb = cells[dirs[1]];
  const std::size_t n = std::size_t(f.na) * std::size_t(f.nb);
  f.count.assign(n, 0);
  f.first.assign(n, {});
  f.second.assign(n, {});
  auto add = [&](const IndexBox& box, CoverItem item) {
    // Clipped to the face: an entry reaching past it is the caller's error, not a crash here.
    const int a0 = std::max(box.lo[dirs[0]], 0), a1 = std::min(box.hi[dirs[0]], f.na);
    const int b0 = std::max(box.lo[dirs[1]], 0), b1 = std::min(box.hi[dirs[1]], f.nb);
    for (int b = b0; b < b1; ++b)
      for (int a = a0; a < a1; ++a) {
        const std::size_t c = f.at(a, b);
        if (f.count[c] == 0) f.first[c] = item;
        if (f.count[c] == 1) f.second[c] = item;
        ++f.count[c];
      }
  };
  for (std::size_t r = 0; r < regions.size(); ++r)
    if (regions[r].side == side) add(regions[r].cells, {CoverItem::Source::region, r});
  for (std::size_t i = 0; i < interfaces.size(); ++i)
    if (interfaces[i].side == side) add(interfaces[i].cells, {CoverItem::Source::interface, i});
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

std::optional<CoverageProblem> find_problem(const std::array<int, 3>& cells,
                                            const std::vector<flow::BoundaryRegion>& regions,
                                            const std::vector<grid::BlockInterface>& interfaces,
                                            bool report_uncovered) {
  auto box_of = [&](const CoverItem& item) -> const IndexBox& {
    return item.source == CoverItem::Source::region ? regions[item.index].cells
                                                    : interfaces[item.index].cells;
  };
  std::optional<CoverageProblem> twice;
  for (int s = 0; s < 6; ++s) {
    const auto side = static_cast<flow::Side>(s);
    const std::array<int, 2> dirs = face_dirs(side);
    const FaceCount f = count_face(cells, regions, interfaces, side, dirs);
    for (int b = 0; b < f.nb; ++b)
      for (int a = 0; a < f.na; ++a) {
        const std::size_t c = f.at(a, b);
        if (f.count[c] == 0 && report_uncovered) {
          CoverageProblem p;
          p.kind = CoverageProblem::Kind::uncovered;
          p.side = side;
          p.dirs = dirs;
          grow_uncovered(f, a, b, p);
          return p;
        }
        if (f.count[c] > 1 && !twice) {
          // Every cell both items cover is covered at least twice: report their common rectangle.
          CoverageProblem p;
          p.kind = CoverageProblem::Kind::covered_twice;
          p.side = side;
          p.dirs = dirs;
          p.first = f.first[c];
          p.second = f.second[c];
          const IndexBox& r1 = box_of(p.first);
          const IndexBox& r2 = box_of(p.second);
          for (int e = 0; e < 2; ++e) {
            p.lo[e] = std::max({r1.lo[dirs[e]], r2.lo[dirs[e]], 0}) + 1;
            p.hi[e] = std::min({r1.hi[dirs[e]], r2.hi[dirs[e]], cells[dirs[e]]});
          }
          twice = p;
        }
      }
  }
  return twice;
}

}  // namespace

bool OpenFace::any() const { return std::find(open.begin(), open.end(), char(1)) != open.end(); }

std::optional<CoverageProblem> find_coverage_problem(const std::array<int, 3>& cells,
                                                     const std::vector<flow::BoundaryRegion>& regions,
                                                     const std::vector<grid::BlockInterface>& interfaces) {
  return find_problem(cells, regions, interfaces, true);
}

std::optional<CoverageProblem> find_covered_twice(const std::array<int, 3>& cells,
                                                  const std::vector<flow::BoundaryRegion>& regions,
                                                  const std::vector<grid::BlockInterface>& interfaces) {
  return find_problem(cells, regions, interfaces, false);
}

std::array<OpenFace, 6> open_faces(const std::array<int, 3>& cells,
                                   const std::vector<flow::BoundaryRegion>& regions,
                                   const std::vector<grid::BlockInterface>& interfaces) {
  std::array<OpenFace, 6> faces;
  for (int s = 0; s < 6; ++s) {
    OpenFace& o = faces[std::size_t(s)];
    o.side = static_cast<flow::Side>(s);
    o.dirs = face_dirs(o.side);
    const FaceCount f = count_face(cells, regions, interfaces, o.side, o.dirs);
    o.na = f.na;
    o.nb = f.nb;
    o.open.resize(f.count.size());
    for (std::size_t c = 0; c < f.count.size(); ++c) o.open[c] = f.count[c] == 0 ? 1 : 0;
  }
  return faces;
}

std::string describe(const CoverageProblem& p, const std::array<int, 3>& cells,
                     const std::vector<std::string>& region_where,
                     const std::vector<grid::BlockInterface>& interfaces) {
  const int d = flow::side_dir(p.side);
  const int at = flow::side_is_high(p.side) ? cells[d] : 1;
  std::string s =
      fmt::format("face {} ({} = {}): cells {} {}..{}, {} {}..{}", flow::to_string(p.side), index_name(d), at,
                  index_name(p.dirs[0]), p.lo[0], p.hi[0], index_name(p.dirs[1]), p.lo[1], p.hi[1]);
  if (p.kind == CoverageProblem::Kind::uncovered) return s + " have no boundary condition or interface";
  auto loc = [&](std::size_t r) {
    return r < region_where.size() ? fmt::format(" ({})", region_where[r]) : std::string();
  };
  auto interface_label = [&](std::size_t i) {
    const std::string origin = i < interfaces.size() ? interfaces[i].origin : std::string();
    if (origin == "automatic") return std::string("an automatic interface");
    return origin.empty() ? fmt::format("interface {}", i + 1) : fmt::format("the interface of {}", origin);
  };
  using Source = CoverItem::Source;
  if (p.first.source == Source::region && p.second.source == Source::region)
    return s + fmt::format(" are covered twice: by regions {}{} and {}{}", p.first.index + 1,
                           loc(p.first.index), p.second.index + 1, loc(p.second.index));
  if (p.first.source == Source::region)
    return s + fmt::format(" are covered twice: by region {}{} and {}", p.first.index + 1, loc(p.first.index),
                           interface_label(p.second.index));
  return s + fmt::format(" are covered twice: by {} and {}", interface_label(p.first.index),
                         interface_label(p.second.index));
}

}  // namespace freeflight::deck
