#include "grid/cartesian_grids.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "grid/metrics.hpp"

namespace freeflight::grid {

namespace {

constexpr char axis_name[] = "xyz";

// How far a length may be from a whole number of cells and still count as one: round-off of a few
// additions of lengths of order 1e3 cells, far below any meaningful fraction of a cell.
constexpr double whole_cell_tolerance = 1e-6;

// The number of cells of `spacing` in `length`, which must be whole (to whole_cell_tolerance).
int whole_cells(double length, double spacing, const std::string& what, const std::string& which) {
  const double n = length / spacing;
  const double rounded = std::round(n);
  if (!(rounded >= 1.0) || std::abs(n - rounded) > whole_cell_tolerance * std::max(1.0, rounded))
    throw InputError(fmt::format("{}: {} = {:.9g} is not a whole number of cells of {:.9g} ({:.9g} cells)",
                                 what, which, length, spacing, n));
  return int(rounded);
}

// The widths of the stretched cells that cover `distance` outward from a core cell of `spacing`: the
// fewest cells growing by at most `stretch`, their common ratio q <= stretch chosen so that they end
// exactly on `distance` (q < 1 only when the distance is shorter than the cells it needs at q = 1).
std::vector<double> stretched_widths(double spacing, double distance, double stretch) {
  std::vector<double> widths;
  if (!(distance > 0.0)) return widths;
  auto reach = [&](double q, int m) {
    double sum = 0.0, w = spacing;
    for (int c = 0; c < m; ++c) sum += (w *= q);
    return sum;
  };
  // The fewest cells: each at least `spacing` wide (stretch >= 1), so at most distance / spacing + 1.
  int m = 0;
  for (double sum = 0.0, w = spacing; sum < distance; ++m) sum += (w *= stretch);
  double lo = 0.0, hi = stretch;
  for (int it = 0; it < 200 && hi - lo > 1e-16 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (reach(mid, m) < distance ? lo : hi) = mid;
  }
  const double q = hi;
  double w = spacing;
  for (int c = 0; c < m; ++c) widths.push_back(w *= q);
  return widths;
}

// The vertex coordinates along one direction: the stretched cells below the core, the uniform core, the
// stretched cells above, with the core's ends and the box's faces exactly where asked.
std::vector<double> background_line(double lo, double core_lo, double core_hi, double hi, int core_cells,
                                    double spacing, double stretch) {
  const std::vector<double> below = stretched_widths(spacing, core_lo - lo, stretch);
  const std::vector<double> above = stretched_widths(spacing, hi - core_hi, stretch);
  std::vector<double> x;
  x.reserve(below.size() + std::size_t(core_cells) + above.size() + 1);
  double at = core_lo;
  std::vector<double> low_part;
  for (double w : below) low_part.push_back(at -= w);
  for (auto it = low_part.rbegin(); it != low_part.rend(); ++it) x.push_back(*it);
  if (!below.empty()) x.front() = lo;
  for (int c = 0; c <= core_cells; ++c) x.push_back(core_lo + (core_hi - core_lo) * c / core_cells);
  x.back() = core_hi;
  at = core_hi;
  for (double w : above) x.push_back(at += w);
  if (!above.empty()) x.back() = hi;
  return x;
}

StructuredBlock tensor_block(const std::array<std::vector<double>, 3>& x, const std::string& name, int index,
                             const std::string& source) {
  const std::array<int, 3> cells{int(x[0].size()) - 1, int(x[1].size()) - 1, int(x[2].size()) - 1};
  StructuredBlock b(name, index, cells, source);
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    b.set_vertex(i, j, k, Vec3{x[0][i], x[1][j], x[2][k]});
  });
  extrapolate_ghost_vertices(b);
  validate_geometry(b);
  return b;
}

GeneratedBlock with_roles(StructuredBlock grid, FaceRole role, GridComponent component) {
  GeneratedBlock g;
  g.grid = std::move(grid);
  for (int s = 0; s < 6; ++s) g.faces.push_back(whole_face(g.grid, static_cast<Side>(s), role));
  g.component = component;
  return g;
}

// A background's whole extent and cell count per direction, for the sizing search.
struct BackgroundCount {
  std::array<int, 3> cells{};
  double total() const { return double(cells[0]) * cells[1] * cells[2]; }
};

BackgroundCount count_cells(const BackgroundParams& p) {
  BackgroundCount c;
  for (int d = 0; d < 3; ++d) {
    const int core = int(std::lround((p.core_hi[d] - p.core_lo[d]) / p.core_spacing));
    c.cells[d] = core + int(stretched_widths(p.core_spacing, p.core_lo[d] - p.lo[d], p.stretch).size()) +
                 int(stretched_widths(p.core_spacing, p.hi[d] - p.core_hi[d], p.stretch).size());
  }
  return c;
}

}  // namespace

GeneratedBlock make_interface_mesh(const InterfaceMeshParams& p) {
  const std::string what = fmt::format("interface mesh '{}'", p.name);
  if (!(p.spacing > 0.0)) throw InputError(fmt::format("{}: spacing {} must be positive", what, p.spacing));
  std::array<std::vector<double>, 3> x;
  for (int d = 0; d < 3; ++d) {
    if (!(p.hi[d] > p.lo[d]))
      throw InputError(fmt::format("{}: hi.{} = {} must exceed lo.{} = {}", what, axis_name[d], p.hi[d],
                                   axis_name[d], p.lo[d]));
    const int n =
        whole_cells(p.hi[d] - p.lo[d], p.spacing, what, fmt::format("hi.{0} - lo.{0}", axis_name[d]));
    for (int c = 0; c <= n; ++c) x[d].push_back(p.lo[d] + (p.hi[d] - p.lo[d]) * c / n);
    x[d].back() = p.hi[d];
  }
  return with_roles(tensor_block(x, p.name, p.index, fmt::format("generator interface mesh '{}'", p.name)),
                    FaceRole::overset, GridComponent::interface_mesh);
}

InterfaceMeshParams size_interface_mesh(const Vec3& inner_lo, const Vec3& inner_hi, double spacing,
                                        double background_spacing, int margin_cells) {
  if (!(spacing > 0.0)) throw InputError(fmt::format("interface mesh: spacing {} must be positive", spacing));
  if (!(background_spacing >= 0.0) || margin_cells < 0)
    throw InputError(
        fmt::format("interface mesh: background spacing {} and margin {} cells must not be negative",
                    background_spacing, margin_cells));
  const double margin = margin_cells * std::max(spacing, background_spacing);
  InterfaceMeshParams p;
  p.spacing = spacing;
  for (int d = 0; d < 3; ++d) {
    if (!(inner_hi[d] >= inner_lo[d]))
      throw InputError(fmt::format("interface mesh: the store grids' box is empty in {} ({} .. {})",
                                   axis_name[d], inner_lo[d], inner_hi[d]));
    const double extent = inner_hi[d] - inner_lo[d] + 2.0 * margin;
    // Whole cells, rounded out (a length just above a whole number from round-off stays that number), and
    // an even number of them, so that no cell centre lies on the store's axis or its planes y = 0, z = 0
    // (a body's polar axis and quadrant cuts, "+" fins' planes), where a donor stencil is least sure to be
    // found: a medium mk84 grid left an orphan at an interface cell centred on the polar axis behind the
    // base.
    int n = std::max(1, int(std::ceil(extent / spacing - whole_cell_tolerance)));
    n += n % 2;
    const double centre = 0.5 * (inner_lo[d] + inner_hi[d]);
    p.lo[d] = centre - 0.5 * n * spacing;
    p.hi[d] = centre + 0.5 * n * spacing;
  }
  return p;
}

GeneratedBlock make_background(const BackgroundParams& p) {
  const std::string what = fmt::format("background '{}'", p.name);
  if (!(p.core_spacing > 0.0))
    throw InputError(fmt::format("{}: core_spacing {} must be positive", what, p.core_spacing));
  if (!(p.stretch >= 1.0))
    throw InputError(fmt::format("{}: stretch {} must be at least 1", what, p.stretch));
  std::array<std::vector<double>, 3> x;
  for (int d = 0; d < 3; ++d) {
    const char a = axis_name[d];
    if (!(p.lo[d] <= p.core_lo[d] && p.core_lo[d] < p.core_hi[d] && p.core_hi[d] <= p.hi[d]))
      throw InputError(
          fmt::format("{0}: need lo.{1} <= core_lo.{1} < core_hi.{1} <= hi.{1} (got {2}, {3}, {4}, {5})",
                      what, a, p.lo[d], p.core_lo[d], p.core_hi[d], p.hi[d]));
    const int core = whole_cells(p.core_hi[d] - p.core_lo[d], p.core_spacing, what,
                                 fmt::format("core_hi.{0} - core_lo.{0}", a));
    x[d] = background_line(p.lo[d], p.core_lo[d], p.core_hi[d], p.hi[d], core, p.core_spacing, p.stretch);
  }
  return with_roles(tensor_block(x, p.name, p.index, fmt::format("generator background '{}'", p.name)),
                    FaceRole::farfield, GridComponent::background);
}

BackgroundParams size_background(const BackgroundSizing& s) {
  const std::string what = "background sizing";
  if (!(s.interface_radius > 0.0) || !(s.store_length > 0.0))
    throw InputError(fmt::format("{}: interface radius {} and store length {} must be positive", what,
                                 s.interface_radius, s.store_length));
  if (!(s.far_field_lengths >= 0.0))
    throw InputError(
        fmt::format("{}: far_field {} store lengths must not be negative", what, s.far_field_lengths));
  if (!(s.stretch >= 1.0))
    throw InputError(fmt::format("{}: stretch {} must be at least 1", what, s.stretch));
  if (s.target_cells < 1)
    throw InputError(fmt::format("{}: target_cells {} must be positive", what, s.target_cells));
  if (s.margin_cells < 0)
    throw InputError(fmt::format("{}: margin of {} cells is negative", what, s.margin_cells));
  if (!(s.min_core_spacing >= 0.0))
    throw InputError(fmt::format("{}: minimum core spacing {} is negative", what, s.min_core_spacing));
  if (s.kind == BackgroundKind::translating && !(s.fall_distance > 0.0))
    throw InputError(
        fmt::format("{}: a translating background needs fall_distance > 0 (got {})", what, s.fall_distance));
  if (!(s.drift_distance >= 0.0) || (s.kind == BackgroundKind::pinned && s.drift_distance != 0.0))
    throw InputError(
        fmt::format("{}: drift_distance {} must be 0 for a pinned background and not negative for a "
                    "translating one",
                    what, s.drift_distance));
  const double fall = s.kind == BackgroundKind::translating ? s.fall_distance : 0.0;
  const double drift = s.kind == BackgroundKind::translating ? s.drift_distance : 0.0;
  const double far = s.far_field_lengths * s.store_length;

  // The box for a core spacing h: the core the sphere (swept by the fall and the drift) plus margin_cells
  // cells, rounded out to whole cells about its middle, and the far field beyond.
  auto params_for = [&](double h) {
    BackgroundParams p;
    p.core_spacing = h;
    p.stretch = s.stretch;
    for (int d = 0; d < 3; ++d) {
      const double reach = s.interface_radius + s.margin_cells * h;
      const double lo = s.centre[d] - reach - (d == 1 ? fall : 0.0);
      const double hi = s.centre[d] + reach + (d == 0 ? drift : 0.0);
      const int n = std::max(1, int(std::ceil((hi - lo) / h - whole_cell_tolerance)));
      const double mid = 0.5 * (lo + hi);
      p.core_lo[d] = mid - 0.5 * n * h;
      p.core_hi[d] = mid + 0.5 * n * h;
      p.lo[d] = p.core_lo[d] - far;
      p.hi[d] = p.core_hi[d] + far;
    }
    return p;
  };
  const double target = double(s.target_cells);
  auto fits = [&](double h) { return count_cells(params_for(h)).total() <= target; };

  // The finest allowed spacing if it fits; else the smallest spacing that fits, by bisection in log h
  // between one that does not fit and one that does. The count falls with h (up to the rounding of whole
  // cells), so the bisection keeps an end that fits and returns it.
  const double size = 2.0 * (s.interface_radius + std::max(fall, drift)) + 2.0 * far;
  if (s.min_core_spacing > 0.0 && fits(s.min_core_spacing)) return params_for(s.min_core_spacing);
  double hi = std::max(s.min_core_spacing, 1e-3 * size);
  while (!fits(hi)) {
    hi *= 2.0;
    // Past a core cell the size of the whole domain the count no longer falls: the margin cells and the
    // stretched far field need that many cells whatever the spacing.
    if (hi > 1e3 * size)
      throw InputError(
          fmt::format("{}: target_cells {} is too small: even the coarsest background ({} cells) exceeds it",
                      what, s.target_cells, std::int64_t(count_cells(params_for(hi)).total())));
  }
  double lo = std::max(s.min_core_spacing, hi / 2.0);
  // The count grows like h^-3, so a few halvings reach a spacing that does not fit (min_core_spacing,
  // when reached, does not: it was tried above).
  while (lo > s.min_core_spacing && fits(lo)) {
    hi = lo;
    lo = std::max(s.min_core_spacing, lo / 2.0);
  }
  for (int it = 0; it < 60 && hi - lo > 1e-6 * hi; ++it) {
    const double mid = lo > 0.0 ? std::sqrt(lo * hi) : 0.5 * hi;
    (fits(mid) ? hi : lo) = mid;
  }
  return params_for(hi);
}

}  // namespace freeflight::grid
