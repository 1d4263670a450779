#include "core/quat.hpp"

namespace freeflight {

Quat Quat::from_matrix(const Mat3& r) {
  // Shepperd: pick the largest of w, x, y, z to divide by, so the result is accurate for any rotation.
  const double t = trace(r);
  Quat q;
  if (t >= r(0, 0) && t >= r(1, 1) && t >= r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + t);
    q = {0.25 * s, (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s};
  } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * r(0, 0) - t);
    q = {(r(2, 1) - r(1, 2)) / s, 0.25 * s, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s};
  } else if (r(1, 1) >= r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * r(1, 1) - t);
    q = {(r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, 0.25 * s, (r(1, 2) + r(2, 1)) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * r(2, 2) - t);
    q = {(r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, 0.25 * s};
  }
  if (q.w < 0.0) q = q * -1.0;  // canonical sign: scalar part non-negative
  return normalized(q);
}

}  // namespace freeflight
