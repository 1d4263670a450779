#include "shock_measure.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flow/gas.hpp"

namespace freeflight::verification {

namespace {

constexpr double deg = M_PI / 180.0;

// tan(theta) of the flow turned by a shock of angle beta (rad) at Mach m.
double tan_theta(double m, double beta, double gamma) {
  const double s = std::sin(beta);
  return 2.0 / std::tan(beta) * (m * m * s * s - 1.0) / (m * m * (gamma + std::cos(2.0 * beta)) + 2.0);
}

// Relative Mach number and pressure of interior cell (i, j, k), from Q (ghosts are not needed).
struct CellValues {
  double mach = 0.0, p = 0.0;
};
CellValues cell_values(const flow::FlowBlock& fb, double gamma, int i, int j, int k) {
  const Vec5 w = flow::to_primitive(flow::get5(fb.q, i, j, k), gamma);
  const Vec3 xt{fb.grid_velocity(i, j, k, 0), fb.grid_velocity(i, j, k, 1), fb.grid_velocity(i, j, k, 2)};
  return {norm(flow::velocity_of(w) - xt) / flow::sound_speed(w, gamma), w[flow::p_p]};
}

struct LineSample {
  double x = 0.0, f = 0.0;
};

// The field along y = const at the cell-centre columns of plane k that reach height y.
std::vector<LineSample> sample_line(const flow::FlowBlock& fb, double gamma, ShockField field, int k,
                                    double y) {
  const auto n = fb.cells();
  std::vector<LineSample> line;
  for (int i = 0; i < n[0]; ++i) {
    for (int j = 0; j + 1 < n[1]; ++j) {
      const Vec3 a = fb.metrics.centroid(i, j, k), b = fb.metrics.centroid(i, j + 1, k);
      if (!(a.y <= y && y < b.y)) continue;
      const double t = (y - a.y) / (b.y - a.y);
      const CellValues va = cell_values(fb, gamma, i, j, k), vb = cell_values(fb, gamma, i, j + 1, k);
      const double below = field == ShockField::pressure ? va.p : va.mach;
      const double above = field == ShockField::pressure ? vb.p : vb.mach;
      line.push_back({a.x + t * (b.x - a.x), below + t * (above - below)});
      break;
    }
  }
  return line;
}

double median(std::vector<double> v) {
  if (v.empty()) throw std::runtime_error("median of no samples");
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Least-squares x = a y + b.
std::pair<double, double> fit_line(const std::vector<ShockPoint>& pts) {
  double sy = 0, sx = 0, syy = 0, sxy = 0;
  const double n = double(pts.size());
  for (const ShockPoint& p : pts) {
    sy += p.y;
    sx += p.x;
    syy += p.y * p.y;
    sxy += p.x * p.y;
  }
  const double a = (n * sxy - sy * sx) / (n * syy - sy * sy);
  return {a, (sx - a * sy) / n};
}

}  // namespace

ObliqueShock oblique_shock_weak(double mach1, double theta_deg, double gamma) {
  const double theta = theta_deg * deg, target = std::tan(theta);
  // theta(beta) rises from 0 at the Mach angle to its maximum, then falls: march up to the first beta
  // that turns the flow far enough, then bisect in that bracket (the weak root).
  const double mu = std::asin(1.0 / mach1);
  const double step = 1e-3;
  double lo = mu, hi = mu;
  while (tan_theta(mach1, hi, gamma) < target) {
    lo = hi;
    hi += step;
    if (hi > 0.5 * M_PI)
      throw std::runtime_error(fmt::format("no attached shock for M {} theta {}", mach1, theta_deg));
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (tan_theta(mach1, mid, gamma) < target ? lo : hi) = mid;
  }
  const double beta = 0.5 * (lo + hi);
  const double mn1 = mach1 * std::sin(beta);
  const double mn2 =
      std::sqrt((1.0 + 0.5 * (gamma - 1.0) * mn1 * mn1) / (gamma * mn1 * mn1 - 0.5 * (gamma - 1.0)));
  ObliqueShock s;
  s.mach1 = mach1;
  s.theta_deg = theta_deg;
  s.beta_deg = beta / deg;
  s.mach2 = mn2 / std::sin(beta - theta);
  s.p2_p1 = 1.0 + 2.0 * gamma / (gamma + 1.0) * (mn1 * mn1 - 1.0);
  return s;
}

ObliqueShock oblique_shock_from_table(const std::filesystem::path& csv, double mach1, double theta_deg) {
  std::ifstream f(csv);
  if (!f) throw std::runtime_error("cannot read " + csv.string());
  std::string line;
  std::vector<std::string> cols;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (cols.empty()) {
      cols = cells;
      continue;
    }
    auto value = [&](const std::string& name) {
      const auto it = std::find(cols.begin(), cols.end(), name);
      if (it == cols.end()) throw std::runtime_error(csv.string() + " has no column " + name);
      return std::stod(cells.at(std::size_t(it - cols.begin())));
    };
    if (std::abs(value("M1") - mach1) < 1e-9 && std::abs(value("theta_deg") - theta_deg) < 1e-9)
      return {mach1, theta_deg, value("beta_deg"), value("M2"), value("p2_p1")};
  }
  throw std::runtime_error(fmt::format("{} has no row for M1 {} theta {}", csv.string(), mach1, theta_deg));
}

RampMeasurement measure_ramp(const flow::FlowBlock& fb, double gamma, ShockField field, double mach1,
                             double p1, double exact_beta_deg) {
  RampMeasurement m;
  const int k = fb.cells()[2] / 2;
  const double f1 = field == ShockField::pressure ? p1 : mach1;
  const double tan_beta = std::tan(exact_beta_deg * deg);
  for (int l = 2; l <= 7; ++l) {
    const double y = 0.1 * l;
    const std::vector<LineSample> s = sample_line(fb, gamma, field, k, y);
    const double xsh = y / tan_beta;
    std::vector<double> window;
    for (const LineSample& v : s)
      if (v.x > xsh + 0.06 && v.x < xsh + 0.16) window.push_back(v.f);
    const double f2 = median(window);
    const double level = 0.5 * (f1 + f2);
    const bool rising = f2 > f1;
    for (std::size_t q = 1; q < s.size(); ++q) {
      const bool past = rising ? s[q].f > level : s[q].f < level;
      if (!past) continue;
      const double t = (level - s[q - 1].f) / (s[q].f - s[q - 1].f);
      m.points.push_back({y, s[q - 1].x + t * (s[q].x - s[q - 1].x), f2 / f1});
      break;
    }
  }
  if (m.points.size() != 6)
    throw std::runtime_error(fmt::format("found the shock on {} of 6 lines", m.points.size()));

  const ShockPoint& p3 = m.points[1];
  const ShockPoint& p6 = m.points[4];
  m.beta_two_line = std::atan2(p6.y - p3.y, p6.x - p3.x) / deg;
  m.x0_two_line = p3.x - p3.y * (p6.x - p3.x) / (p6.y - p3.y);
  const auto [a, b] = fit_line(m.points);
  m.beta_lsq = std::atan(1.0 / a) / deg;
  m.x0_lsq = b;
  double sxy = 0, syy = 0;
  for (const ShockPoint& p : m.points) {
    sxy += p.x * p.y;
    syy += p.y * p.y;
  }
  m.beta_corner = std::atan(syy / sxy) / deg;

  // The uniform region behind the shock.
  double sw = 0, sm = 0, sp = 0;
  m.mach2_min = 1e300;
  m.mach2_max = -1e300;
  for_each_index(fb.q.layout().interior(), [&](int i, int j, int kk) {
    const Vec3 c = fb.metrics.centroid(i, j, kk);
    const double phi = std::atan2(c.y, c.x) / deg, r = std::hypot(c.x, c.y);
    if (!(c.x > 0 && phi > 15.0 + 4.0 && phi < m.beta_corner - 6.0 && r > 0.25 && r < 0.9)) return;
    const CellValues v = cell_values(fb, gamma, i, j, kk);
    const double vol = fb.metrics.volume(i, j, kk);
    sw += vol;
    sm += vol * v.mach;
    sp += vol * v.p;
    m.mach2_min = std::min(m.mach2_min, v.mach);
    m.mach2_max = std::max(m.mach2_max, v.mach);
    ++m.region_cells;
  });
  if (m.region_cells == 0) throw std::runtime_error("no cell in the post-shock region");
  m.mach2 = sm / sw;
  m.p2_p1 = sp / sw / p1;
  return m;
}

double max_mach_relative_difference(const flow::FlowBlock& a, const flow::FlowBlock& b, double gamma) {
  if (a.cells() != b.cells()) throw std::runtime_error("solutions on different grids");
  double d = 0.0;
  for_each_index(a.q.layout().interior(), [&](int i, int j, int k) {
    d = std::max(d, std::abs(cell_values(a, gamma, i, j, k).mach - cell_values(b, gamma, i, j, k).mach));
  });
  return d;
}

}  // namespace freeflight::verification
