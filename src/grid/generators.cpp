#include "grid/generators.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "core/error.hpp"
#include "grid/exact_turn.hpp"
#include "grid/geometric_spacing.hpp"
#include "grid/metrics.hpp"

namespace freeflight::grid {

namespace {

// s(xi) for the tanh clustering of strength delta > 0 (delta -> 0: uniform).
double tanh_low(double xi, double delta) { return 1.0 + std::tanh(delta * (xi - 1.0)) / std::tanh(delta); }
double tanh_both(double xi, double delta) {
  return 0.5 * (1.0 + std::tanh(delta * (xi - 0.5)) / std::tanh(0.5 * delta));
}

void check_cells(const std::array<int, 3>& cells, const std::string& what) {
  for (int d = 0; d < 3; ++d)
    if (cells[d] < 1)
      throw InputError(
          fmt::format("{}: {} cells in direction {} (need at least 1)", what, cells[d], "ijk"[d]));
}

// geometric_points, with a wall spacing beyond the uniform one refused (the user's number).
std::vector<double> geometric(int cells, double first, const std::string& what) {
  if (first != 0.0 && !(first > 0.0 && first <= 1.0 / cells))
    throw InputError(
        fmt::format("{}: wall spacing {} must lie in (0, {:.6g}] (the uniform spacing of {} cells)", what,
                    first, 1.0 / cells, cells));
  return geometric_points(cells, first);
}

StructuredBlock finish(StructuredBlock b) {
  extrapolate_ghost_vertices(b);
  validate_geometry(b);
  return b;
}

}  // namespace

std::vector<double> distribution(int cells, const Clustering& c, const std::string& what) {
  std::vector<double> s(static_cast<std::size_t>(cells) + 1);
  for (int m = 0; m <= cells; ++m) s[m] = double(m) / cells;
  if (c.end == ClusterEnd::none) return s;
  const bool both = c.end == ClusterEnd::both;
  const double uniform = both ? 1.0 / cells : 1.0 / cells;
  if (!(c.first_spacing > 0.0 && c.first_spacing < uniform))
    throw InputError(
        fmt::format("{}: first spacing {} must lie between 0 and the uniform spacing {:.6g} of {} cells",
                    what, c.first_spacing, uniform, cells));
  auto profile = [&](double xi, double delta) { return both ? tanh_both(xi, delta) : tanh_low(xi, delta); };
  // First spacing decreases monotonically with delta; bisect in log(delta).
  double lo = 1e-6, hi = 200.0;
  if (profile(1.0 / cells, hi) > c.first_spacing)
    throw InputError(
        fmt::format("{}: first spacing {} is too small for {} cells", what, c.first_spacing, cells));
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    (profile(1.0 / cells, mid) > c.first_spacing ? lo : hi) = mid;
  }
  const double delta = std::sqrt(lo * hi);
  for (int m = 1; m < cells; ++m) s[m] = profile(double(m) / cells, delta);
  if (c.end == ClusterEnd::high)
    for (int m = 0; m <= cells; ++m) s[m] = 1.0 - profile(double(cells - m) / cells, delta);
  s[0] = 0.0;
  s[cells] = 1.0;
  return s;
}

StructuredBlock make_box(const BoxParams& p) {
  const std::string what = fmt::format("box generator '{}'", p.name);
  check_cells(p.cells, what);
  std::array<std::vector<double>, 3> s;
  for (int d = 0; d < 3; ++d) {
    if (!(p.hi[d] > p.lo[d]))
      throw InputError(
          fmt::format("{}: hi.{} = {} must exceed lo.{} = {}", what, "xyz"[d], p.hi[d], "xyz"[d], p.lo[d]));
    s[d] = distribution(p.cells[d], p.clustering[d], fmt::format("{} direction {}", what, "ijk"[d]));
  }
  StructuredBlock b(p.name, p.index, p.cells, fmt::format("generator box '{}'", p.name));
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    b.set_vertex(i, j, k,
                 Vec3{p.lo.x + (p.hi.x - p.lo.x) * s[0][i], p.lo.y + (p.hi.y - p.lo.y) * s[1][j],
                      p.lo.z + (p.hi.z - p.lo.z) * s[2][k]});
  });
  return finish(std::move(b));
}

StructuredBlock make_ramp(const RampParams& p) {
  const std::string what = fmt::format("ramp generator '{}'", p.name);
  check_cells(p.cells, what);
  const double max_angle = 80.0 * std::numbers::pi / 180.0;
  if (!(std::abs(p.angle) < max_angle))
    throw InputError(fmt::format("{}: angle {} rad outside (-80, 80) deg", what, p.angle));
  if (!(p.upstream_length >= 0.0) || !(p.ramp_length > 0.0) || !(p.height > 0.0) || !(p.span > 0.0))
    throw InputError(
        fmt::format("{}: lengths must be positive (upstream {} >= 0, ramp {}, height {}, span {})", what,
                    p.upstream_length, p.ramp_length, p.height, p.span));
  const double top_of_ramp = p.ramp_length * std::tan(p.angle);
  if (!(top_of_ramp < p.height))
    throw InputError(fmt::format("{}: the ramp rises to y = {:.6g}, not below the top y = {:.6g}", what,
                                 top_of_ramp, p.height));
  const int ni = p.cells[0];
  int nup = p.upstream_cells;
  if (nup == 0 && p.upstream_length > 0.0)
    nup = std::max(1, int(std::lround(ni * p.upstream_length / (p.upstream_length + p.ramp_length))));
  if (nup < 0 || nup >= ni || (nup == 0) != (p.upstream_length == 0.0))
    throw InputError(
        fmt::format("{}: {} upstream cells of {} in i (need 1..{} when upstream_length > 0, else 0)", what,
                    nup, ni, ni - 1));
  std::vector<double> x(static_cast<std::size_t>(ni) + 1);
  for (int i = 0; i <= nup; ++i) x[i] = -p.upstream_length + p.upstream_length * i / std::max(nup, 1);
  for (int i = nup; i <= ni; ++i) x[i] = p.ramp_length * double(i - nup) / (ni - nup);
  x[nup] = 0.0;  // the corner exactly
  const std::vector<double> s = distribution(p.cells[1], p.wall_clustering, what + " wall clustering");
  const double slope = std::tan(p.angle);
  StructuredBlock b(p.name, p.index, p.cells, fmt::format("generator ramp '{}'", p.name));
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    const double yw = x[i] > 0.0 ? x[i] * slope : 0.0;
    b.set_vertex(i, j, k, Vec3{x[i], yw + s[j] * (p.height - yw), p.span * k / p.cells[2]});
  });
  return finish(std::move(b));
}

StructuredBlock make_wavy_box(const WavyBoxParams& p) {
  const std::string what = fmt::format("wavy box generator '{}'", p.name);
  check_cells(p.cells, what);
  const Vec3 L = p.hi - p.lo;
  for (int d = 0; d < 3; ++d)
    if (!(L[d] > 0.0)) throw InputError(fmt::format("{}: hi.{} must exceed lo.{}", what, "xyz"[d], "xyz"[d]));
  auto stretch = [&](double xi) {
    return std::abs(p.stretching) < 1e-12 ? xi : std::expm1(p.stretching * xi) / std::expm1(p.stretching);
  };
  const double two_pi = 2.0 * std::numbers::pi;
  StructuredBlock b(p.name, p.index, p.cells, fmt::format("generator wavy box '{}'", p.name));
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    const std::array<double, 3> s{stretch(double(i) / p.cells[0]), stretch(double(j) / p.cells[1]),
                                  stretch(double(k) / p.cells[2])};
    Vec3 v;
    for (int d = 0; d < 3; ++d) {
      const double s1 = s[(d + 1) % 3], s2 = s[(d + 2) % 3];
      v[d] = p.lo[d] +
             L[d] * (s[d] + p.shear * s1 + p.amplitude * std::sin(two_pi * s1) * std::sin(two_pi * s2));
    }
    b.set_vertex(i, j, k, v);
  });
  return finish(std::move(b));
}

StructuredBlock make_cylinder_block(const CylinderOGridParams& p) {
  const std::string what = fmt::format("cylinder O-grid generator '{}'", p.name);
  check_cells(p.cells, what);
  if (!(p.radius > 0.0) || !(p.outer_radius > p.radius) || !(p.span > 0.0))
    throw InputError(fmt::format("{}: need 0 < radius ({}) < outer_radius ({}) and span ({}) > 0", what,
                                 p.radius, p.outer_radius, p.span));
  if (p.cells[0] < 3)
    throw InputError(fmt::format("{}: {} cells around (need at least 3)", what, p.cells[0]));
  if (p.blocks < 1 || p.cells[0] % p.blocks != 0)
    throw InputError(
        fmt::format("{}: {} cells around cannot be cut into {} equal blocks", what, p.cells[0], p.blocks));
  if (p.block < 0 || p.block >= p.blocks)
    throw InputError(fmt::format("{}: block {} of {} (0-based)", what, p.block, p.blocks));
  const int around = p.cells[0] / p.blocks;
  const std::vector<double> s = geometric(p.cells[1], p.wall_spacing, what);
  StructuredBlock b(
      p.name, p.index, {around, p.cells[1], p.cells[2]},
      fmt::format("generator cylinder O-grid '{}' block {} of {}", p.name, p.block + 1, p.blocks));
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    // theta = -2 pi g / N: clockwise seen from +z, so that i x j = +z.
    const auto [c, sn] = cos_sin_turn(-(p.block * around + i), p.cells[0]);
    const double r = j == p.cells[1] ? p.outer_radius : p.radius + (p.outer_radius - p.radius) * s[j];
    b.set_vertex(i, j, k, Vec3{r * c, r * sn, p.span * k / p.cells[2]});
  });
  return finish(std::move(b));
}

StructuredBlock make_sphere(const SphereParams& p) {
  const std::string what = fmt::format("sphere generator '{}'", p.name);
  check_cells(p.cells, what);
  if (!(p.radius > 0.0) || !(p.outer_radius > p.radius))
    throw InputError(
        fmt::format("{}: need 0 < radius ({}) < outer_radius ({})", what, p.radius, p.outer_radius));
  if (p.cells[1] < 2 || p.cells[2] < 3)
    throw InputError(fmt::format("{}: {} polar and {} azimuthal cells (need at least 2 and 3)", what,
                                 p.cells[1], p.cells[2]));
  const std::vector<double> s = geometric(p.cells[0], p.wall_spacing, what);
  StructuredBlock b(p.name, p.index, p.cells, fmt::format("generator sphere '{}'", p.name));
  const int nj = p.cells[1];
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    const double r = i == p.cells[0] ? p.outer_radius : p.radius + (p.outer_radius - p.radius) * s[i];
    // Polar angle pi j / nj as half a turn of 2 nj: exact on the axis (sin = 0) and at the equator.
    const auto [cp, sp] = cos_sin_turn(j, 2 * nj);
    const auto [ca, sa] = cos_sin_turn(k, p.cells[2]);
    b.set_vertex(i, j, k, Vec3{r * sp * ca, r * sp * sa, r * cp});
  });
  return finish(std::move(b));
}

}  // namespace freeflight::grid
