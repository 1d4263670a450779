#include "grid/body_of_revolution.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/error.hpp"
#include "grid/body_meridian.hpp"
#include "grid/exact_turn.hpp"
#include "grid/geometric_spacing.hpp"
#include "grid/metrics.hpp"

namespace freeflight::grid {

namespace {

constexpr double pi = std::numbers::pi;
using meridian::Piece;

struct Point2 {
  double x = 0.0, r = 0.0;
};

// The meridian the generator walks: from the axis ahead of the nose (a flat front face when the profile
// starts off the axis) over the profile to the axis behind the base (a flat base face likewise), by
// arclength. Conic pieces carry a table of chord lengths over their parameter to invert arclength; the
// points themselves always come from the exact piece (meridian::piece_point), so they lie on the profile.
class Walk {
 public:
  explicit Walk(const BodyProfile& profile) {
    pieces_ = meridian::profile_pieces(profile);
    const Piece& first = pieces_.front();
    if (first.r0 > 0.0) pieces_.insert(pieces_.begin(), vertical(first.x0, 0.0, first.r0));
    const Piece& last = pieces_.back();
    if (last.r1 > 0.0) pieces_.push_back(vertical(last.x1, last.r1, 0.0));
    double s = 0.0;
    for (const Piece& c : pieces_) {
      start_.push_back(s);
      std::vector<double> table(samples + 1, 0.0);
      double x0, r0;
      meridian::piece_point(c, 0.0, x0, r0);
      for (int m = 1; m <= samples; ++m) {
        double x, r;
        meridian::piece_point(c, double(m) / samples, x, r);
        table[m] = table[m - 1] + std::hypot(x - x0, r - r0);
        x0 = x;
        r0 = r;
      }
      s += table.back();
      tables_.push_back(std::move(table));
    }
    length_ = s;
  }

  double length() const { return length_; }
  const std::vector<Piece>& pieces() const { return pieces_; }
  double piece_start(std::size_t m) const { return start_[m]; }

  Point2 at(double s) const {
    std::size_t m = 0;
    while (m + 1 < pieces_.size() && s >= start_[m + 1]) ++m;
    const std::vector<double>& t = tables_[m];
    const double local = std::clamp(s - start_[m], 0.0, t.back());
    double u = 1.0;
    if (local < t.back()) {
      const auto it = std::upper_bound(t.begin(), t.end(), local);
      const std::size_t n = std::size_t(it - t.begin()) - 1;
      u = (double(n) + (local - t[n]) / (t[n + 1] - t[n])) / samples;
    }
    Point2 p;
    meridian::piece_point(pieces_[m], u, p.x, p.r);
    return p;
  }

 private:
  static constexpr int samples = 512;
  static Piece vertical(double x, double r0, double r1) {
    Piece c;
    c.x0 = c.x1 = x;
    c.r0 = r0;
    c.r1 = r1;
    return c;
  }
  std::vector<Piece> pieces_;
  std::vector<double> start_;
  std::vector<std::vector<double>> tables_;
  double length_ = 0.0;
};

// Where the surface points cluster: the nose tip, every kink of the walk (slope breaks, the base corner, a
// flat front's corner) and a tail that closes onto the axis along the profile. Returns arclengths,
// increasing, 0 and the length included (the last one a cluster point only for a closing tail).
struct Knots {
  std::vector<double> s;
  std::vector<char> clustered;
};
Knots knots_of(const Walk& w, bool every_junction) {
  Knots k;
  k.s.push_back(0.0);
  k.clustered.push_back(1);
  const auto& pieces = w.pieces();
  for (std::size_t m = 0; m + 1 < pieces.size(); ++m) {
    const double jump =
        meridian::piece_tangent_angle(pieces[m + 1], false) - meridian::piece_tangent_angle(pieces[m], true);
    if (every_junction || std::abs(jump) > 1e-12) {
      k.s.push_back(w.piece_start(m + 1));
      k.clustered.push_back(1);
    }
  }
  const bool flat_base = pieces.back().x0 == pieces.back().x1;
  k.s.push_back(w.length());
  k.clustered.push_back(flat_base ? 0 : 1);
  return k;
}

// Arclengths of the cells' points along the walk: the spacing grows linearly (a geometric ratio of
// exp(growth) per cell) from `first` at every cluster point up to a plateau chosen so that exactly `cells`
// cells fit; when even no plateau leaves too many cells, the first spacing grows instead. Each knot is a
// point, with the cells between knots in proportion to the spacing function's integral there.
std::vector<double> surface_distribution(const Knots& knots, double length, int cells, double first,
                                         const std::string& what) {
  const int intervals = int(knots.s.size()) - 1;
  if (cells < intervals)
    throw InputError(
        fmt::format("{}: axial_cells = {} cannot hold the {} segments between the profile's "
                    "corners and breaks (need at least {})",
                    what, cells, intervals, intervals));
  const double growth = std::log(1.15);
  auto spacing = [&](double s, double plateau, double d0) {
    double h = plateau;
    for (std::size_t c = 0; c < knots.s.size(); ++c)
      if (knots.clustered[c]) h = std::min(h, d0 + growth * std::abs(s - knots.s[c]));
    return h;
  };
  // Xi(s) = integral of ds / h on samples that follow h (steps of h / 16), knots among them.
  std::vector<double> ss, xi;
  auto tabulate = [&](double plateau, double d0) {
    ss.assign(1, 0.0);
    xi.assign(1, 0.0);
    for (int c = 0; c < intervals; ++c) {
      double s = knots.s[c];
      const double end = knots.s[c + 1];
      while (s < end) {
        const double h0 = spacing(s, plateau, d0);
        const double next = std::min(end, s + h0 / 16.0);
        const double h1 = spacing(next, plateau, d0);
        xi.push_back(xi.back() + 0.5 * (next - s) * (1.0 / h0 + 1.0 / h1));
        ss.push_back(next);
        s = next;
      }
    }
    return xi.back();
  };
  const double huge = 1e300;
  if (length / cells <= first) {
    tabulate(length / cells, first);  // uniform: the cells are at most as long as asked for
  } else if (tabulate(huge, first) <= cells) {
    double lo = length / cells, hi = first + length;  // the plateau: I(lo) >= cells >= I(hi)
    for (int it = 0; it < 80; ++it) {
      const double mid = std::sqrt(lo * hi);
      (tabulate(mid, first) > cells ? lo : hi) = mid;
    }
    tabulate(std::sqrt(lo * hi), first);
  } else {
    double lo = first, hi = length / cells;  // the first spacing: I(lo) > cells >= I(hi)
    for (int it = 0; it < 80; ++it) {
      const double mid = std::sqrt(lo * hi);
      (tabulate(huge, mid) > cells ? lo : hi) = mid;
    }
    tabulate(huge, std::sqrt(lo * hi));
  }
  // Cells per knot interval, at least one each.
  std::vector<double> xi_knot(knots.s.size());
  for (std::size_t c = 0; c < knots.s.size(); ++c)
    xi_knot[c] = xi[std::size_t(std::lower_bound(ss.begin(), ss.end(), knots.s[c]) - ss.begin())];
  std::vector<int> n(knots.s.size());
  for (std::size_t c = 0; c < n.size(); ++c) n[c] = int(std::lround(cells * xi_knot[c] / xi.back()));
  n.front() = 0;
  n.back() = cells;
  for (std::size_t c = 1; c + 1 < n.size(); ++c) n[c] = std::max(n[c], n[c - 1] + 1);
  for (std::size_t c = n.size() - 1; c-- > 1;) n[c] = std::min(n[c], n[c + 1] - 1);
  std::vector<double> s(std::size_t(cells) + 1);
  for (int c = 0; c < intervals; ++c) {
    s[n[c]] = knots.s[c];
    for (int m = n[c] + 1; m < n[c + 1]; ++m) {
      const double target = xi_knot[c] + (xi_knot[c + 1] - xi_knot[c]) * (m - n[c]) / (n[c + 1] - n[c]);
      const std::size_t a = std::size_t(std::upper_bound(xi.begin(), xi.end(), target) - xi.begin()) - 1;
      s[m] = ss[a] + (ss[a + 1] - ss[a]) * (target - xi[a]) / (xi[a + 1] - xi[a]);
    }
  }
  s[cells] = length;
  return s;
}

// Normal angles (from +x, in the meridian plane) at the surface points, smoothed by `passes` of a
// (1, 2, 1) / 4 filter with the two axis points held at pi (forward) and 0 (aft): the corners' jumps
// spread over a few cells, so neighbouring radial lines fan out instead of crossing.
std::vector<double> smoothed_normal_angles(const std::vector<Point2>& p, int passes) {
  const std::size_t n = p.size();
  std::vector<double> a(n);
  a.front() = pi;
  a.back() = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double tx0 = p[i].x - p[i - 1].x, tr0 = p[i].r - p[i - 1].r;
    const double tx1 = p[i + 1].x - p[i].x, tr1 = p[i + 1].r - p[i].r;
    const double l0 = std::hypot(tx0, tr0), l1 = std::hypot(tx1, tr1);
    const double tx = tx0 / l0 + tx1 / l1, tr = tr0 / l0 + tr1 / l1;
    a[i] = std::atan2(tx, -tr);  // the tangent turned a quarter turn towards the outside
  }
  for (std::size_t i = 1; i < n; ++i) {  // continuous, so the filter does not average across +-pi
    while (a[i] - a[i - 1] > pi) a[i] -= 2.0 * pi;
    while (a[i] - a[i - 1] < -pi) a[i] += 2.0 * pi;
  }
  std::vector<double> b = a;
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 1; i + 1 < n; ++i) b[i] = 0.25 * (a[i - 1] + 2.0 * a[i] + a[i + 1]);
    std::swap(a, b);
  }
  for (double& v : a) v = std::clamp(v, 0.0, pi);
  return a;
}

// Normal angles at arclengths `at` averaged over the walk with a Gaussian of width `width` (arclength):
// the direction each radial line heads for the outer boundary. Averaging over a length comparable to the
// outer distance keeps rays from a concave corner apart until they reach the outer curve. The angle is
// continued past the ends by reflection in the axis (about pi ahead of the nose, about 0 behind the base),
// so the averages are exactly pi and 0 at the two axis points and turn smoothly away from them.
std::vector<double> averaged_normal_angles(const Walk& w, const std::vector<double>& at, double width) {
  const int m = 4000;
  std::vector<double> s(m), a(m);
  Point2 prev = w.at(0.0);
  for (int n = 0; n < m; ++n) {
    const Point2 next = w.at(w.length() * (n + 1) / m);
    s[n] = w.length() * (n + 0.5) / m;
    a[n] = std::atan2(next.x - prev.x, -(next.r - prev.r));
    if (n > 0) {
      while (a[n] - a[n - 1] > pi) a[n] -= 2.0 * pi;
      while (a[n] - a[n - 1] < -pi) a[n] += 2.0 * pi;
    }
    prev = next;
  }
  std::vector<double> out(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    double sum = 0.0, weight = 0.0;
    auto add = [&](double si, double ai) {
      const double u = (si - at[i]) / width;
      if (std::abs(u) > 4.0) return;
      const double g = std::exp(-0.5 * u * u);
      sum += g * ai;
      weight += g;
    };
    for (int n = 0; n < m; ++n) {
      add(s[n], a[n]);
      add(-s[n], 2.0 * pi - a[n]);
      add(2.0 * w.length() - s[n], -a[n]);
    }
    out[i] = std::clamp(sum / weight, 0.0, pi);
  }
  out.front() = pi;
  out.back() = 0.0;
  return out;
}

// The outer boundary's meridian: the superellipse |(x - xm) / A|^p + |r / B|^p = 1 through the poles
// outer_distance ahead of the nose and behind the base and outer_distance above the body's widest point.
struct Outer {
  double xm = 0.0, a = 1.0, b = 1.0, p = 2.0;
  double level(double x, double r) const {
    return std::pow(std::abs(x - xm) / a, p) + std::pow(std::abs(r) / b, p) - 1.0;
  }
  Point2 at(double psi) const {  // psi = pi at the front pole, 0 at the aft pole
    const double c = std::cos(psi), s = std::sin(psi);
    return {xm + a * std::copysign(std::pow(std::abs(c), 2.0 / p), c), b * std::pow(std::abs(s), 2.0 / p)};
  }
  // Where the ray from P (inside) along angle theta leaves the curve.
  Point2 hit(const Point2& from, double theta) const {
    const double dx = std::cos(theta), dr = std::sin(theta);
    auto f = [&](double t) { return level(from.x + t * dx, from.r + t * dr); };
    double lo = 0.0, hi = a + b;
    while (f(hi) < 0.0) hi *= 2.0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (f(mid) < 0.0 ? lo : hi) = mid;
    }
    const double t = 0.5 * (lo + hi);
    return {from.x + t * dx, from.r + t * dr};
  }
};

// The exponent: the roundest (2, an ellipse; a circle for a sphere) whose curve stays at least 0.8 of
// outer_distance from every body point, squarer for a long body whose ellipse would cut in near the nose.
Outer outer_curve(const Walk& w, double d) {
  std::vector<Point2> body;
  const int nb = 1000;
  double rmax = 0.0;
  for (int m = 0; m <= nb; ++m) {
    body.push_back(w.at(w.length() * m / nb));
    rmax = std::max(rmax, body.back().r);
  }
  const double xs = w.pieces().front().x0, xe = w.pieces().back().x1;
  Outer o;
  o.xm = 0.5 * (xs + xe);
  o.a = 0.5 * (xe - xs) + d;
  o.b = rmax + d;
  for (double p : {2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0}) {
    o.p = p;
    double nearest = 1e300;
    for (int m = 0; m <= 400; ++m) {
      const Point2 q = o.at(pi * m / 400);
      for (const Point2& b : body) nearest = std::min(nearest, std::hypot(q.x - b.x, q.r - b.r));
    }
    if (nearest >= 0.8 * d) break;
  }
  return o;
}

// A radial line from the wall point a, leaving along the unit vector n, to the outer point b:
// x(eta) = a + eta |b - a| ((1 - w) n + w e), e the unit vector from a to b and w = 3 eta^2 - 2 eta^3, so it
// starts along n and ends on the straight line at b. Points are placed by arclength fraction (a table of
// the arclength over eta inverted linearly; the points themselves come from the formula).
class RadialLine {
 public:
  RadialLine(Point2 a, Point2 b, double nx, double nr, double bend = 1.0)
      : a_(a), b_(b), nx_(nx), nr_(nr), bend_(bend) {
    chord_ = std::hypot(b.x - a.x, b.r - a.r);
    ex_ = (b.x - a.x) / chord_;
    er_ = (b.r - a.r) / chord_;
    arc_.assign(samples + 1, 0.0);
    Point2 prev = a;
    for (int m = 1; m <= samples; ++m) {
      const Point2 v = at(double(m) / samples);
      arc_[m] = arc_[m - 1] + std::hypot(v.x - prev.x, v.r - prev.r);
      prev = v;
    }
  }
  double length() const { return arc_.back(); }
  Point2 at(double eta) const {
    if (eta >= 1.0) return b_;
    const double t = std::min(1.0, eta / bend_);
    const double w = t * t * (3.0 - 2.0 * t), h = eta * chord_;
    return {a_.x + h * ((1.0 - w) * nx_ + w * ex_), a_.r + h * ((1.0 - w) * nr_ + w * er_)};
  }
  Point2 at_arclength(double fraction) const {  // fraction of length() in [0, 1]
    if (fraction <= 0.0) return a_;
    if (fraction >= 1.0) return b_;
    const double target = fraction * arc_.back();
    const std::size_t m = std::size_t(std::upper_bound(arc_.begin(), arc_.end(), target) - arc_.begin()) - 1;
    return at((double(m) + (target - arc_[m]) / (arc_[m + 1] - arc_[m])) / samples);
  }

 private:
  static constexpr int samples = 1024;
  Point2 a_, b_;
  double nx_, nr_, bend_, ex_ = 0.0, er_ = 0.0, chord_ = 0.0;
  std::vector<double> arc_;
};

void check_params(const BodyOfRevolutionParams& p, const std::string& what) {
  check_profile(p.profile, what);
  if (p.axial_cells < 2)
    throw InputError(fmt::format("{}: axial_cells = {} (need at least 2)", what, p.axial_cells));
  if (p.radial_cells < 0)
    throw InputError(fmt::format("{}: radial_cells = {} must not be negative (0: from growth_ratio)", what,
                                 p.radial_cells));
  if (p.topology == RevolutionTopology::quadrants) {
    if (p.around_cells < 4 || p.around_cells % 4 != 0)
      throw InputError(
          fmt::format("{}: around_cells = {} must be a positive multiple of 4 for the quadrants topology",
                      what, p.around_cells));
    if (p.sector_quadrants < 1 || p.sector_quadrants > 4)
      throw InputError(fmt::format("{}: sector_quadrants = {} must lie in 1..4", what, p.sector_quadrants));
  } else if (p.around_cells < 3) {
    throw InputError(
        fmt::format("{}: around_cells = {} (need at least 3 for the seam topology)", what, p.around_cells));
  }
  if (!(p.outer_distance > 0.0) || !std::isfinite(p.outer_distance))
    throw InputError(fmt::format("{}: outer_distance = {} must be positive", what, p.outer_distance));
  if (!(p.wall_spacing >= 0.0) || !std::isfinite(p.wall_spacing))
    throw InputError(fmt::format("{}: wall_spacing = {} must not be negative", what, p.wall_spacing));
  if (!(p.surface_spacing >= 0.0) || !std::isfinite(p.surface_spacing))
    throw InputError(fmt::format("{}: surface_spacing = {} must not be negative", what, p.surface_spacing));
  if (!std::isfinite(p.roll)) throw InputError(fmt::format("{}: roll = {} is not finite", what, p.roll));
  if (p.radial_cells == 0) {
    if (!(p.wall_spacing > 0.0))
      throw InputError(
          fmt::format("{}: radial_cells = 0 needs a wall_spacing > 0 to grow from (growth_ratio)", what));
    if (!(p.growth_ratio > 1.0) || !std::isfinite(p.growth_ratio))
      throw InputError(
          fmt::format("{}: growth_ratio = {} must exceed 1 when radial_cells = 0", what, p.growth_ratio));
  }
  if (p.outer_role != FaceRole::overset && p.outer_role != FaceRole::farfield)
    throw InputError(
        fmt::format("{}: outer boundary role '{}' (need overset or farfield)", what, name_of(p.outer_role)));
}

}  // namespace

std::vector<GeneratedBlock> make_body_of_revolution(const BodyOfRevolutionParams& p) {
  const std::string what = fmt::format("body of revolution generator '{}'", p.name);
  check_params(p, what);
  const Walk walk(p.profile);
  const int ni = p.axial_cells;
  const double first = p.surface_spacing > 0.0 ? p.surface_spacing : 0.25 * walk.length() / ni;
  const std::vector<double> s =
      surface_distribution(knots_of(walk, !p.profile.table.empty()), walk.length(), ni, first, what);
  std::vector<Point2> wall(std::size_t(ni) + 1);
  for (int i = 0; i <= ni; ++i) wall[i] = walk.at(s[i]);
  wall.front().r = 0.0;
  wall.back().r = 0.0;

  // Radial lines: leave the wall along lightly smoothed normals, bend into the straight line to where the
  // normals averaged over half the outer distance (at most a quarter of the meridian: a short body, as a
  // sphere far out, would otherwise average every line to the same direction and fold the grid) meet the
  // outer curve.
  const std::vector<double> near = smoothed_normal_angles(wall, 8);
  const std::vector<double> far =
      averaged_normal_angles(walk, s, std::min(0.5 * p.outer_distance, 0.25 * walk.length()));
  const Outer outer = outer_curve(walk, p.outer_distance);
  for (int i = 1; i < ni; ++i)
    if (!(outer.level(wall[i].x, wall[i].r) < 0.0))
      throw InputError(
          fmt::format("{}: outer_distance = {} is too small for this profile: the outer boundary "
                      "cuts the body near x = {:.6g}",
                      what, p.outer_distance, wall[i].x));
  // Concave corners turning by more than 0.4 rad (23 deg; gentler ones need nothing): the lines from their
  // two faces head for each other, so near one they bend into their straight part sooner, within a
  // fraction of their distance to the corner (smaller the sharper the corner), but not within 5 % of their
  // length, where the wall's own cells are.
  std::vector<std::array<double, 2>> concave;  // arclength, turn
  for (std::size_t m = 0; m + 1 < walk.pieces().size(); ++m) {
    const double turn = meridian::piece_tangent_angle(walk.pieces()[m + 1], false) -
                        meridian::piece_tangent_angle(walk.pieces()[m], true);
    if (turn > 0.4) concave.push_back({walk.piece_start(m + 1), turn});
  }
  std::vector<RadialLine> lines;
  double longest = 0.0, shortest = 1e300;
  for (int i = 0; i <= ni; ++i) {
    Point2 tip = outer.hit(wall[i], far[i]);
    if (i == 0) tip = {wall[0].x - p.outer_distance, 0.0};
    if (i == ni) tip = {wall[ni].x + p.outer_distance, 0.0};
    const double nx = i == 0 ? -1.0 : (i == ni ? 1.0 : std::cos(near[i]));
    const double nr = i == 0 || i == ni ? 0.0 : std::sin(near[i]);
    const double chord = std::hypot(tip.x - wall[i].x, tip.r - wall[i].r);
    double bend = 1.0;
    for (const auto& c : concave)
      bend = std::min(bend, 0.15 * std::abs(s[i] - c[0]) / std::tan(0.5 * c[1]) / chord);
    bend = std::max(bend, 0.05);
    lines.emplace_back(wall[i], tip, nx, nr, bend);
    longest = std::max(longest, lines.back().length());
    shortest = std::min(shortest, lines.back().length());
  }
  int nj = p.radial_cells;
  if (nj == 0) {
    const double q = p.growth_ratio;
    const double count = std::ceil(std::log1p(longest * (q - 1.0) / p.wall_spacing) / std::log(q));
    if (!(count <= 10000.0))
      throw InputError(
          fmt::format("{}: growth_ratio = {} from wall_spacing = {} needs {} cells to reach the "
                      "outer boundary {:.6g} away (at most 10000)",
                      what, q, p.wall_spacing, count, longest));
    nj = std::max(1, int(count));
  }
  if (p.wall_spacing * nj > shortest)
    throw InputError(
        fmt::format("{}: wall_spacing = {} times {} radial cells exceeds the shortest radial line "
                    "{:.6g} (outer_distance): reduce wall_spacing or radial_cells",
                    what, p.wall_spacing, nj, shortest));

  // The meridian-plane points (x, r) of every (i, j), computed once for all azimuths: geometric in the
  // arclength of each line from a first step of wall_spacing.
  std::vector<Point2> plane((std::size_t(ni) + 1) * (std::size_t(nj) + 1));
  for (int i = 0; i <= ni; ++i) {
    const RadialLine& line = lines[i];
    const std::vector<double> sigma = geometric_points(nj, p.wall_spacing / line.length());
    for (int j = 0; j <= nj; ++j) {
      Point2 v = line.at_arclength(sigma[j]);
      if (i == 0 || i == ni) v.r = 0.0;  // the polar axes exactly
      plane[std::size_t(j) * (ni + 1) + i] = v;
    }
  }

  const int nk = p.around_cells;
  const bool quadrants = p.topology == RevolutionTopology::quadrants;
  const int blocks = quadrants ? p.sector_quadrants : 1;
  const int per_block = quadrants ? nk / 4 : nk;
  const double cr = std::cos(p.roll), sr = std::sin(p.roll);
  std::vector<GeneratedBlock> out;
  for (int q = 0; q < blocks; ++q) {
    const std::string name = quadrants ? fmt::format("{}_q{}", p.name, q + 1) : p.name;
    const std::string source =
        quadrants ? fmt::format("generator body of revolution '{}' quadrant {}", p.name, q + 1)
                  : fmt::format("generator body of revolution '{}'", p.name);
    GeneratedBlock g;
    g.grid = StructuredBlock(name, p.first_index + q, {ni, nj, per_block}, source);
    for (int k = 0; k <= per_block; ++k) {
      const auto [c, sn] = cos_sin_turn(q * per_block + k, nk);
      const double cphi = cr * c - sr * sn, sphi = sr * c + cr * sn;
      for (int j = 0; j <= nj; ++j)
        for (int i = 0; i <= ni; ++i) {
          const Point2 v = plane[std::size_t(j) * (ni + 1) + i];
          g.grid.set_vertex(i, j, k, v.r == 0.0 ? Vec3{v.x, 0.0, 0.0} : Vec3{v.x, v.r * cphi, v.r * sphi});
        }
    }
    extrapolate_ghost_vertices(g.grid);
    validate_geometry(g.grid);
    const bool open_low = quadrants && blocks < 4 && q == 0;
    const bool open_high = quadrants && blocks < 4 && q == blocks - 1;
    g.faces = {whole_face(g.grid, Side::imin, FaceRole::polar_axis),
               whole_face(g.grid, Side::imax, FaceRole::polar_axis),
               whole_face(g.grid, Side::jmin, FaceRole::wall),
               whole_face(g.grid, Side::jmax, p.outer_role),
               whole_face(g.grid, Side::kmin, open_low ? FaceRole::symmetry : FaceRole::joined),
               whole_face(g.grid, Side::kmax, open_high ? FaceRole::symmetry : FaceRole::joined)};
    g.component = GridComponent::body;
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace freeflight::grid
