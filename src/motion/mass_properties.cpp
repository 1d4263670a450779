#include "motion/mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace freeflight::motion {

std::array<double, 3> symmetric_eigenvalues(const Mat3& m) {
  // Smith (1961): eigenvalues of a symmetric 3x3 from the trace, the deviator's norm and its determinant.
  const double off = m(0, 1) * m(0, 1) + m(0, 2) * m(0, 2) + m(1, 2) * m(1, 2);
  const double q = trace(m) / 3.0;
  if (off == 0.0) {
    std::array<double, 3> e{m(0, 0), m(1, 1), m(2, 2)};
    std::sort(e.begin(), e.end());
    return e;
  }
  const double d0 = m(0, 0) - q, d1 = m(1, 1) - q, d2 = m(2, 2) - q;
  const double p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0);
  const Mat3 b = (m - Mat3::identity() * q) * (1.0 / p);
  const double r = std::clamp(determinant(b) / 2.0, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double e_max = q + 2.0 * p * std::cos(phi);
  const double e_min = q + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
  const double e_mid = 3.0 * q - e_max - e_min;
  return {e_min, e_mid, e_max};
}

bool is_symmetric(const Mat3& m, double relative_tolerance) {
  const double scale = std::abs(m(0, 0)) + std::abs(m(1, 1)) + std::abs(m(2, 2));
  const double tol = relative_tolerance * scale;
  return std::abs(m(0, 1) - m(1, 0)) <= tol && std::abs(m(0, 2) - m(2, 0)) <= tol &&
         std::abs(m(1, 2) - m(2, 1)) <= tol;
}

bool is_positive_definite(const Mat3& m) {
  if (!is_symmetric(m)) return false;
  // Sylvester's criterion on the leading minors: exact for symmetric matrices and free of eigen round-off.
  const double m1 = m(0, 0);
  const double m2 = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  return m1 > 0.0 && m2 > 0.0 && determinant(m) > 0.0;
}

bool satisfies_triangle_inequality(const Mat3& m, double relative_tolerance) {
  if (!is_symmetric(m)) return false;
  const auto e = symmetric_eigenvalues(m);
  // The largest principal moment is the only one that can exceed the sum of the others.
  return e[2] <= (e[0] + e[1]) * (1.0 + relative_tolerance);
}

}  // namespace freeflight::motion
