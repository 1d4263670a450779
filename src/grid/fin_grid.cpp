#include "grid/fin_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/error.hpp"
#include "grid/geometric_spacing.hpp"
#include "grid/metrics.hpp"

namespace freeflight::grid {

namespace {

constexpr double pi = std::numbers::pi;
// The power of (1 - g) that confines an O-grid line's turn from the wall normal to about the inner tenth
// of its way out (make_fin_grid): of 1 to 16, 8 and more give the presets' fins their best cells at every
// resolution; 12 keeps the turn gentle where the wall spacing is coarse.
constexpr double bend_power = 12.0;

std::string generator_name(const FinParams& p) { return fmt::format("fin generator '{}'", p.name); }

// The section's largest thickness as a fraction of its chord.
double thickness_ratio(const FinSection& s) {
  if (s.shape == FinSectionShape::naca4) return ((s.naca[2] - '0') * 10 + (s.naca[3] - '0')) / 100.0;
  return s.thickness;
}

double tip_cap_of(const FinParams& p) {
  return p.tip_cap > 0.0 ? p.tip_cap : thickness_ratio(p.section) * p.planform.tip_chord;
}

double chord_at(const FinPlanform& f, double s) {
  return f.root_chord + (f.tip_chord - f.root_chord) * s / f.span;
}

// The rounded tip cap: the thickness scale sqrt(1 - ((s - s_cap) / cap)^2) over the last `cap` of the
// span, exactly 0 at (and beyond) the tip so that the wall closes there.
double thickness_scale(const FinParams& p, double cap, double s) {
  if (s >= p.planform.span) return 0.0;
  const double s_cap = p.planform.span - cap;
  if (s <= s_cap) return 1.0;
  const double q = (s - s_cap) / cap;
  return q >= 1.0 ? 0.0 : std::sqrt(1.0 - q * q);
}

struct Station {
  double s = 0.0, chord = 1.0, le = 0.0, scale = 1.0;
};

Station station_at(const FinParams& p, double cap, double s) {
  // Beyond the tip the slit keeps the tip chord (the planform ends at the tip).
  const double sp = std::min(s, p.planform.span);
  return {s, chord_at(p.planform, sp), p.root_le_x + sp * std::tan(p.planform.le_sweep),
          thickness_scale(p, cap, s)};
}

// Planform coordinates (x aft, s along the span, n normal) to the body frame, the cant about the hinge
// axis included (Rodrigues' rotation about e_s through (hinge_x, 0, 0)).
Vec3 place(const FinParams& p, double x, double s, double n) {
  const Vec3 e_s{0.0, std::cos(p.roll), std::sin(p.roll)};
  const Vec3 e_n{0.0, -e_s.z, e_s.y};  // x_hat cross e_s
  const Vec3 hinge{p.hinge_x, 0.0, 0.0};
  const Vec3 v = Vec3{x - p.hinge_x, 0.0, 0.0} + (p.root_radius + s) * e_s + n * e_n;
  if (p.cant == 0.0) return hinge + v;
  const double c = std::cos(p.cant), sn = std::sin(p.cant);
  return hinge + c * v + sn * cross(e_s, v) + (1.0 - c) * dot(e_s, v) * e_s;
}

// The wall point at surface parameter t of the lower or upper surface at a station, in planform
// coordinates (x, n): the section's y/c lies along -e_n so that (i, j, k) are right-handed.
std::array<double, 2> wall_xn(const FinParams& p, const Station& st, double t, bool upper) {
  const auto [x, y] = section_surface_point(p.section, t, upper, st.scale);
  return {st.le + st.chord * x, -st.chord * y};
}

// cos and sin of the outer ellipse's eccentric angle pi (1 - t) at surface parameter t, the sine exactly 0
// at both edges (t = 0 and 1), so that the lines from the edges stay on the chord line.
std::pair<double, double> eccentric_angle(double t) {
  if (t <= 0.5) return {-std::cos(pi * t), std::sin(pi * t)};
  return {std::cos(pi * (1.0 - t)), std::sin(pi * (1.0 - t))};
}

// Points a = w_0 < ... < w_n = b spaced in proportion to `spacing` (equidistribution of its inverse, a
// trapezoid sum over fine steps inverted by linear interpolation): a spacing that grows linearly gives
// geometric cells whose ratio adapts to the cell count.
template <class Spacing>
std::vector<double> equidistributed(double a, double b, int n, const Spacing& spacing) {
  const int fine = 64 * n;
  std::vector<double> cumulative(std::size_t(fine) + 1, 0.0);
  const double dw = (b - a) / fine;
  for (int m = 1; m <= fine; ++m)
    cumulative[std::size_t(m)] = cumulative[std::size_t(m - 1)] +
                                 0.5 * dw * (1.0 / spacing(a + (m - 1) * dw) + 1.0 / spacing(a + m * dw));
  std::vector<double> w(std::size_t(n) + 1);
  w[0] = a;
  w[std::size_t(n)] = b;
  int m = 0;
  for (int q = 1; q < n; ++q) {
    const double target = cumulative.back() * q / n;
    while (cumulative[std::size_t(m + 1)] < target) ++m;
    const double f =
        (target - cumulative[std::size_t(m)]) / (cumulative[std::size_t(m + 1)] - cumulative[std::size_t(m)]);
    w[std::size_t(q)] = a + (m + f) * dw;
  }
  return w;
}

// Span stations s_0 = -root_depth < ... < s_span_cells = span (the tip) < ... < span + tip_extension.
// On the wall they are equidistributed in w (w = s below the cap, s_cap + cap asin((s - s_cap) / cap) over
// it, so the cap is uniform in the angle of its rounding and its steep closing is resolved) for a spacing
// smallest at the body junction s = 0 (a station) and toward the tip, growing linearly away from both. The
// last wall cell spans the cap's last 30 deg (the thickness from half to zero): a station closer to the tip
// would be nearly flat, its edge cells' corners nearly straight (skewed). The extension continues the last
// spacing geometrically, with one ratio from the tip on.
std::vector<double> span_stations(const FinParams& p, double cap) {
  const double d = p.root_depth, span = p.planform.span, s_cap = span - cap;
  const double w_last = s_cap + pi * cap / 3.0;  // the station below the tip: thickness scale cos(60 deg)
  const int nk = p.span_cells;
  const double h_junction = 0.5 * (d + span) / nk, h_tip = pi * cap / 6.0, growth = 0.25;
  auto spacing = [&](double w) {
    return std::min(h_junction + growth * std::abs(w), h_tip + growth * (w_last - w));
  };
  auto s_of = [&](double w) { return w <= s_cap ? w : s_cap + cap * std::sin((w - s_cap) / cap); };
  // The root's cells in proportion to its share of the equidistribution.
  const std::vector<double> probe = equidistributed(-d, w_last, 4 * (nk - 1), spacing);
  int below = 0;
  while (probe[std::size_t(below + 1)] < 0.0) ++below;
  const int n_root = std::clamp(int(std::lround(below / 4.0)), 1, nk - 2);
  std::vector<double> s;
  s.reserve(std::size_t(nk + p.tip_cells) + 1);
  for (double w : equidistributed(-d, 0.0, n_root, spacing)) s.push_back(w);
  const std::vector<double> outer = equidistributed(0.0, w_last, nk - 1 - n_root, spacing);
  for (std::size_t m = 1; m < outer.size(); ++m) s.push_back(s_of(outer[m]));
  s.push_back(span);
  // Beyond the tip: h q + h q^2 + ... + h q^n = tip_extension.
  const double h = span - s[s.size() - 2], n = p.tip_cells, target = p.tip_extension / h;
  auto sum = [&](double q) { return std::abs(q - 1.0) < 1e-12 ? n : q * (std::pow(q, n) - 1.0) / (q - 1.0); };
  double lo = 1e-6, hi = 1.0;
  while (sum(hi) < target) hi *= 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sum(mid) < target ? lo : hi) = mid;
  }
  const double q = 0.5 * (lo + hi);
  double step = h, at = span;
  for (int m = 1; m <= p.tip_cells; ++m) {
    step *= q;
    at += step;
    s.push_back(m == p.tip_cells ? span + p.tip_extension : at);
  }
  return s;
}

void check_params(const FinParams& p, const std::string& what) {
  const FinPlanform& f = p.planform;
  auto positive = [&](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(fmt::format("{}: {} = {} must be positive", what, key, v));
  };
  positive(f.root_chord, "root_chord");
  positive(f.tip_chord, "tip_chord");
  positive(f.span, "span");
  if (!(std::abs(f.le_sweep) < 80.0 * pi / 180.0))
    throw InputError(
        fmt::format("{}: le_sweep = {} deg must lie within (-80, 80) deg", what, f.le_sweep * 180.0 / pi));
  check_section(p.section, what);
  positive(p.root_radius, "root_radius");
  positive(p.root_depth, "root_depth");
  if (!(p.root_depth < p.root_radius))
    throw InputError(fmt::format(
        "{}: root_depth = {} must be less than the root radius {} (the root plane stays on the fin's side of "
        "the body axis)",
        what, p.root_depth, p.root_radius));
  if (!(p.tip_cap >= 0.0))
    throw InputError(fmt::format("{}: tip_cap = {} must be positive (0: automatic)", what, p.tip_cap));
  if (!(tip_cap_of(p) < f.span))
    throw InputError(
        fmt::format("{}: tip_cap = {} must be less than the span {}", what, tip_cap_of(p), f.span));
  if (!std::isfinite(p.roll) || !std::isfinite(p.hinge_x) || !std::isfinite(p.root_le_x))
    throw InputError(fmt::format("{}: roll, hinge_x and root_le_x must be finite", what));
  if (!(std::abs(p.cant) < 0.5 * pi))
    throw InputError(
        fmt::format("{}: cant = {} deg must lie within (-90, 90) deg", what, p.cant * 180.0 / pi));
  if (p.chord_cells < 8 || p.chord_cells % 2 != 0)
    throw InputError(fmt::format("{}: chord_cells = {} must be even and at least 8 (half on each surface)",
                                 what, p.chord_cells));
  if (p.normal_cells < 1)
    throw InputError(fmt::format("{}: normal_cells = {} must be at least 1", what, p.normal_cells));
  if (p.span_cells < 4)
    throw InputError(fmt::format("{}: span_cells = {} must be at least 4", what, p.span_cells));
  if (p.tip_cells < 1)
    throw InputError(fmt::format("{}: tip_cells = {} must be at least 1", what, p.tip_cells));
  positive(p.outer_distance, "outer_distance");
  positive(p.tip_extension, "tip_extension");
  if (!(p.wall_spacing >= 0.0 && p.wall_spacing * p.normal_cells < p.outer_distance))
    throw InputError(fmt::format(
        "{}: wall_spacing = {} must lie in [0, {:.6g}) (outer_distance / normal_cells; 0: uniform)", what,
        p.wall_spacing, p.outer_distance / p.normal_cells));
}

// The slopes dy/dx (chord units) of the zero-thickness section's (the mean line's) first segments from
// the leading and trailing edges as the generator divides it into `half` cells per surface, and the
// edges' y/c: the directions in which the grid's lines leave the edges of a cambered slit.
struct EdgeSlopes {
  double le = 0.0, te = 0.0, le_y = 0.0, te_y = 0.0;
};

EdgeSlopes edge_slopes(const FinSection& s, int half) {
  const auto le = section_surface_point(s, 0.0, false, 0.0), te = section_surface_point(s, 1.0, false, 0.0);
  const auto le1 = section_surface_point(s, 1.0 / half, false, 0.0);
  const auto te1 = section_surface_point(s, double(half - 1) / half, false, 0.0);
  return {(le1[1] - le[1]) / (le1[0] - le[0]), (te[1] - te1[1]) / (te[0] - te1[0]), le[1], te[1]};
}

// The largest |y/c| of the section at a thickness scale: the outer ellipse's height above the chord.
double section_height(const FinSection& s, double scale) {
  double h = 0.0;
  for (int m = 0; m <= 256; ++m)
    for (bool upper : {false, true})
      h = std::max(h, std::abs(section_surface_point(s, m / 256.0, upper, scale)[1]));
  return h;
}

std::vector<FaceRegion> face_roles(const StructuredBlock& b, int tip_station) {
  const auto n = b.cells();
  std::vector<FaceRegion> faces{
      whole_face(b, Side::imin, FaceRole::joined), whole_face(b, Side::imax, FaceRole::joined),
      whole_face(b, Side::jmax, FaceRole::overset), whole_face(b, Side::kmin, FaceRole::overset),
      whole_face(b, Side::kmax, FaceRole::overset)};
  faces.push_back({Side::jmin, IndexBox{{0, 0, 0}, {n[0], 1, tip_station}}, FaceRole::wall});
  faces.push_back({Side::jmin, IndexBox{{0, 0, tip_station}, {n[0], 1, n[2]}}, FaceRole::joined});
  return faces;
}

}  // namespace

FinHinge fin_hinge(const FinParams& p) {
  return {Vec3{p.hinge_x, 0.0, 0.0}, Vec3{0.0, std::cos(p.roll), std::sin(p.roll)}};
}

Vec3 fin_surface_point(const FinParams& p, double u, double s) {
  const Station st = station_at(p, tip_cap_of(p), s);
  // section_point(u) with the thickness (about the mean line) scaled for the tip cap.
  u = std::clamp(u, 0.0, 1.0);
  const bool upper = u > 0.5;
  const auto [xn, nn] = wall_xn(p, st, upper ? 2.0 * u - 1.0 : 1.0 - 2.0 * u, upper);
  return place(p, xn, s, nn);
}

double fin_volume(const FinParams& p) {
  const FinPlanform& f = p.planform;
  const double cap = tip_cap_of(p), s_cap = f.span - cap, d = p.root_depth;
  auto c2 = [&](double s) { return chord_at(f, s) * chord_at(f, s); };
  // c(s)^2 is quadratic: Simpson is exact below the cap.
  const double below = (s_cap + d) / 6.0 * (c2(-d) + 4.0 * c2(0.5 * (s_cap - d)) + c2(s_cap));
  // Over the cap s = s_cap + cap sin(phi): the thickness scale is cos(phi), ds = cap cos(phi) dphi; the
  // integrand is smooth and composite Simpson with 200 intervals is exact to round-off for it.
  const int m = 200;
  const double h = 0.5 * pi / m;
  double sum = 0.0;
  for (int q = 0; q <= m; ++q) {
    const double phi = q * h, w = (q == 0 || q == m) ? 1.0 : (q % 2 ? 4.0 : 2.0);
    sum += w * c2(s_cap + cap * std::sin(phi)) * std::cos(phi) * std::cos(phi) * cap;
  }
  return section_area(p.section) * (below + sum * h / 3.0);
}

GeneratedBlock make_fin_grid(const FinParams& p) {
  const std::string what = generator_name(p);
  check_params(p, what);
  const double cap = tip_cap_of(p);
  const std::vector<double> stations = span_stations(p, cap);
  const int ni = p.chord_cells, half = ni / 2, nj = p.normal_cells, nk = p.span_cells + p.tip_cells;
  const std::vector<double> g = geometric_points(nj, p.wall_spacing / p.outer_distance);
  StructuredBlock b(p.name, p.index, {ni, nj, nk}, fmt::format("generator fin '{}'", p.name));
  const EdgeSlopes slopes = edge_slopes(p.section, half);
  for (int k = 0; k <= nk; ++k) {
    const Station st = station_at(p, cap, stations[std::size_t(k)]);
    // The outer curve: an ellipse about the chord, outer_distance beyond both edges and above the section,
    // at the eccentric angle nu = pi (1 - t) of the wall point's surface parameter t. For a flat chord
    // (the slit) the straight lines from wall to ellipse are chords of a convex half-ellipse that keep
    // their order, so they never cross: the grid stays valid around zero thickness. A cambered slit is
    // curved: the ellipse is sheared so that the lines from both edges continue the slit's end segments
    // (each edge's two cells then meet at a straight angle, not a fold).
    const double a = 0.5 * st.chord + p.outer_distance;
    const double bb = p.outer_distance + st.chord * section_height(p.section, st.scale);
    const double x_front = st.le - p.outer_distance, x_back = st.le + st.chord + p.outer_distance;
    const double y_front = st.chord * slopes.le_y - slopes.le * p.outer_distance;
    const double y_back = st.chord * slopes.te_y + slopes.te * p.outer_distance;
    auto shear = [&](double x) { return y_front + (y_back - y_front) * (x - x_front) / (x_back - x_front); };
    std::vector<std::array<double, 2>> wall(std::size_t(ni) + 1), outer(std::size_t(ni) + 1);
    for (int i = 0; i <= ni; ++i) {
      const bool upper = i > half;
      // The same t for vertex i and its mirror ni - i (bit for bit: the tip slit and the seam).
      const double t = upper ? double(i - half) / half : double(half - i) / half;
      wall[std::size_t(i)] = wall_xn(p, st, t, upper);
      const auto [cos_nu, sin_nu] = eccentric_angle(t);
      const double xo = st.le + 0.5 * st.chord + a * cos_nu;
      outer[std::size_t(i)] = {xo, -((upper ? bb : -bb) * sin_nu + shear(xo))};
    }
    for (int i = 0; i < ni; ++i) {
      // Each line leaves the wall along its normal (so the wall cells are orthogonal, and the cells next to
      // a thin edge do not lean flat against the chord) and turns into the straight line to its outer
      // point: x(g) = w + (o - w) g + (n_w |o - w| - (o - w)) g (1 - g)^12, linear in g where the normal
      // points at o. At the two edges the normal is that straight line (the slit's corners stay straight).
      const auto [xw, nw] = wall[std::size_t(i)];
      const auto [xo, no] = outer[std::size_t(i)];
      const double length = std::hypot(xo - xw, no - nw);
      std::array<double, 2> normal{(xo - xw) / length, (no - nw) / length};
      if (i != 0 && i != half) {
        const auto& prev = wall[std::size_t(i - 1)];
        const auto& next = wall[std::size_t(i + 1)];
        const double tx = next[0] - prev[0], tn = next[1] - prev[1], tl = std::hypot(tx, tn);
        normal = {tn / tl, -tx / tl};  // i runs clockwise in (x, n): the outward normal is on its right
      }
      for (int j = 0; j <= nj; ++j) {
        const double q = g[std::size_t(j)], turn = q * std::pow(1.0 - q, bend_power);
        const double x = j == nj ? xo : xw + (xo - xw) * q + (normal[0] * length - (xo - xw)) * turn;
        const double n = j == nj ? no : nw + (no - nw) * q + (normal[1] * length - (no - nw)) * turn;
        b.set_vertex(i, j, k, place(p, x, st.s, n));
      }
    }
    for (int j = 0; j <= nj; ++j) b.set_vertex(ni, j, k, b.vertex(0, j, k));  // the trailing-edge seam
  }
  GeneratedBlock out;
  out.faces = face_roles(b, p.span_cells);
  extrapolate_ghost_vertices(b);
  validate_geometry(b);
  out.grid = std::move(b);
  out.component = GridComponent::fin;
  out.fin = 0;  // which fin of a store: make_store_grids numbers them
  return out;
}

}  // namespace freeflight::grid
