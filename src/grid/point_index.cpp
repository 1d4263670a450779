#include "grid/point_index.hpp"

#include <algorithm>

namespace freeflight::grid {

PointIndex::PointIndex(std::vector<Vec3> points) : m_points(std::move(points)) {
  m_order.resize(m_points.size());
  for (std::size_t n = 0; n < m_order.size(); ++n) m_order[n] = n;
  m_dir.assign(m_points.size(), 0);
  build(0, m_order.size());
}

void PointIndex::build(std::size_t lo, std::size_t hi) {
  if (hi - lo <= 1) return;
  // Split along the direction of largest extent, so flat point sets (a block face) split well.
  Vec3 a = m_points[m_order[lo]], b = a;
  for (std::size_t n = lo + 1; n < hi; ++n) {
    const Vec3& p = m_points[m_order[n]];
    for (int d = 0; d < 3; ++d) {
      a[d] = std::min(a[d], p[d]);
      b[d] = std::max(b[d], p[d]);
    }
  }
  int dir = 0;
  for (int d = 1; d < 3; ++d)
    if (b[d] - a[d] > b[dir] - a[dir]) dir = d;
  const std::size_t mid = (lo + hi) / 2;
  std::nth_element(m_order.begin() + std::ptrdiff_t(lo), m_order.begin() + std::ptrdiff_t(mid),
                   m_order.begin() + std::ptrdiff_t(hi),
                   [&](std::size_t p, std::size_t q) { return m_points[p][dir] < m_points[q][dir]; });
  m_dir[mid] = static_cast<std::uint8_t>(dir);
  build(lo, mid);
  build(mid + 1, hi);
}

void PointIndex::within(const Vec3& x, double radius, std::vector<std::size_t>& hits) const {
  search(0, m_order.size(), x, radius, hits);
}

void PointIndex::search(std::size_t lo, std::size_t hi, const Vec3& x, double radius,
                        std::vector<std::size_t>& hits) const {
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    const Vec3& p = m_points[m_order[mid]];
    if (norm2(p - x) <= radius * radius) hits.push_back(m_order[mid]);
    if (hi - lo == 1) return;
    const int dir = m_dir[mid];
    // Points left of mid have coordinate <= p[dir], right of it >= p[dir] (ties may lie on both sides).
    const bool left = x[dir] - radius <= p[dir];
    const bool right = x[dir] + radius >= p[dir];
    if (left && right) {
      search(lo, mid, x, radius, hits);
      lo = mid + 1;
    } else if (left) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
}

}  // namespace freeflight::grid
