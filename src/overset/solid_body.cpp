#include "overset/solid_body.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "overset/box_tree.hpp"

namespace freeflight::overset {

namespace {

using Tri = std::array<std::uint32_t, 3>;

// --- Exact 2-D orientation in the (y, z) plane --------------------------------------------------------
// orient(a, b, q) = (b.y - a.y)(q.z - a.z) - (b.z - a.z)(q.y - a.y): positive when q lies left of a -> b.
// A floating-point filter (Shewchuk's error bound for this form) decides almost every case; the rest are
// summed exactly as an expansion of the six coordinate products (each split exactly by an fma).

struct Expansion {
  double c[16];
  int n = 0;
  // Adds b exactly (Shewchuk's GROW-EXPANSION with zero elimination): the components stay
  // non-overlapping and increasing in magnitude, so the last one carries the sign.
  void add(double b) {
    double q = b;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const double x = q + c[i];
      const double bv = x - q;
      const double av = x - bv;
      const double h = (q - av) + (c[i] - bv);
      q = x;
      if (h != 0.0) c[m++] = h;
    }
    if (q != 0.0) c[m++] = q;
    n = m;
  }
  void add_product(double a, double b) {
    const double x = a * b;
    add(std::fma(a, b, -x));
    add(x);
  }
  int sign() const { return n == 0 ? 0 : (c[n - 1] > 0.0 ? 1 : -1); }
};

int orient_exact(double ay, double az, double by, double bz, double qy, double qz) {
  const double left = (by - ay) * (qz - az), right = (bz - az) * (qy - ay);
  const double det = left - right;
  constexpr double eps = 0x1p-53;
  constexpr double bound = (3.0 + 16.0 * eps) * eps;
  if (std::abs(det) > bound * (std::abs(left) + std::abs(right))) return det > 0.0 ? 1 : -1;
  // by qz - by az - ay qz - bz qy + bz ay + az qy (the ay az terms cancel exactly).
  Expansion e;
  e.add_product(by, qz);
  e.add_product(-by, az);
  e.add_product(-ay, qz);
  e.add_product(-bz, qy);
  e.add_product(bz, ay);
  e.add_product(az, qy);
  return e.sign();
}

// The orientation of the query point moved symbolically to q + (eps, eps^2) in (y, z): never zero for a
// non-degenerate edge, and antisymmetric in (a, b), so the two triangles of a shared edge see the point on
// the same side of it and exactly one of them (or, seen from a vertex, exactly one of its fan) owns it.
int orient_symbolic(const Vec3& a, const Vec3& b, const Vec3& q) {
  const int s = orient_exact(a.y, a.z, b.y, b.z, q.y, q.z);
  if (s != 0) return s;
  // d orient / d eps = -(b.z - a.z); d orient / d eps^2 = b.y - a.y.
  if (b.z != a.z) return b.z < a.z ? 1 : -1;
  if (b.y != a.y) return b.y > a.y ? 1 : -1;
  return 0;  // the edge projects to a point: the triangle is seen edge-on
}

// --- Point-triangle distance (the closest point by Voronoi regions, Ericson §5.1.5) ----------------------
double distance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return norm2(ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return norm2(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return norm2(ap - ab * (d1 / (d1 - d3)));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return norm2(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return norm2(ap - ac * (d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return norm2(bp - (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double sum = va + vb + vc;
  if (sum == 0.0) {  // a degenerate (zero-area) triangle: the nearest of its edges
    auto seg = [&](const Vec3& u, const Vec3& v) {
      const Vec3 uv = v - u;
      const double l2 = norm2(uv);
      const double t = l2 > 0.0 ? std::clamp(dot(p - u, uv) / l2, 0.0, 1.0) : 0.0;
      return norm2(p - (u + uv * t));
    };
    return std::min({seg(a, b), seg(b, c), seg(c, a)});
  }
  const double v = vb / sum, w = vc / sum;
  return norm2(ap - ab * v - ac * w);
}

std::string point_text(const Vec3& p) {
  std::ostringstream s;
  s.precision(10);
  s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return s.str();
}

// Every undirected edge in exactly two triangles that walk it in opposite directions.
void check_closed(const TriSurface& s) {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, int>> edges;  // (low, high, +1: walked low->high)
  edges.reserve(3 * s.triangles.size());
  for (const Tri& t : s.triangles) {
    for (std::uint32_t v : t)
      if (v >= s.points.size()) throw std::invalid_argument("solid body: a triangle names a missing point");
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t p = t[std::size_t(e)], q = t[std::size_t((e + 1) % 3)];
      edges.emplace_back(std::min(p, q), std::max(p, q), p < q ? 1 : -1);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    int walk = 0;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i]))
      walk += std::get<2>(edges[j++]);
    if (j - i != 2 || walk != 0) {
      const std::string edge = "edge " + point_text(s.points[std::get<0>(edges[i])]) + " - " +
                               point_text(s.points[std::get<1>(edges[i])]);
      if (j - i != 2)
        throw std::invalid_argument("solid body: the surface is not closed: " + edge + " is used by " +
                                    std::to_string(j - i) + " triangle(s), not 2");
      throw std::invalid_argument("solid body: the surface is not consistently oriented: " + edge +
                                  " is walked twice in the same direction");
    }
    i = j;
  }
}

}  // namespace

SolidBody::SolidBody(TriSurface surface, double on_tolerance) : m_surface(std::move(surface)) {
  check_closed(m_surface);
  std::vector<Box3> boxes(m_surface.triangles.size());
  for (std::size_t t = 0; t < boxes.size(); ++t)
    for (std::uint32_t v : m_surface.triangles[t]) {
      boxes[t].include(m_surface.points[v]);
      m_bounds.include(m_surface.points[v]);
    }
  if (!boxes.empty()) m_tolerance = on_tolerance * norm(m_bounds.hi - m_bounds.lo);
  m_tree = std::make_shared<const BoxTree>(boxes);
}

PointSide SolidBody::classify(const Vec3& p) const {
  if (!m_tree || m_tree->empty()) return PointSide::outside;
  const double t = m_tolerance;
  const Vec3 tv{t, t, t};
  if (!Box3{m_bounds.lo - tv, m_bounds.hi + tv}.contains(p)) return PointSide::outside;
  const auto& pts = m_surface.points;
  const auto& tris = m_surface.triangles;

  bool on = false;
  m_tree->for_each_overlapping(Box3{p - tv, p + tv}, [&](int id) {
    const Tri& tri = tris[std::size_t(id)];
    on = distance2(p, pts[tri[0]], pts[tri[1]], pts[tri[2]]) <= t * t;
    return on;
  });
  if (on) return PointSide::on_surface;

  // Parity of the crossings of the ray p + s e_x, s > 0. The point is farther than the tolerance from
  // every triangle, so a crossing's x differs from p.x by more than rounding.
  bool inside = false;
  const Box3 ray{p, {m_bounds.hi.x, p.y, p.z}};
  m_tree->for_each_overlapping(ray, [&](int id) {
    const Tri& tri = tris[std::size_t(id)];
    const Vec3 &a = pts[tri[0]], &b = pts[tri[1]], &c = pts[tri[2]];
    const int o1 = orient_symbolic(a, b, p);
    if (o1 == 0) return false;
    if (orient_symbolic(b, c, p) != o1 || orient_symbolic(c, a, p) != o1) return false;
    // The (y, z) point lies inside the projection: the crossing of the triangle's plane.
    const Vec3 n = cross(b - a, c - a);
    const double x =
        n.x != 0.0 ? a.x - (n.y * (p.y - a.y) + n.z * (p.z - a.z)) / n.x : (a.x + b.x + c.x) / 3.0;
    if (x > p.x) inside = !inside;
    return false;
  });
  return inside ? PointSide::inside : PointSide::outside;
}

}  // namespace freeflight::overset
