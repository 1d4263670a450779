#pragma once
// A k-d tree over a fixed set of points for radius queries: built in O(n log n), a query costs
// O(log n + hits). Interface detection uses it to find coincident vertices without comparing every pair.

#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace freeflight::grid {

class PointIndex {
 public:
  PointIndex() = default;
  explicit PointIndex(std::vector<Vec3> points);

  std::size_t size() const { return m_points.size(); }
  const Vec3& point(std::size_t id) const { return m_points[id]; }

  // Appends to `hits` the ids (positions in the constructor's vector) of all points within `radius` of
  // `x` (distance <= radius), in no particular order.
  void within(const Vec3& x, double radius, std::vector<std::size_t>& hits) const;

 private:
  void build(std::size_t lo, std::size_t hi);
  void search(std::size_t lo, std::size_t hi, const Vec3& x, double radius,
              std::vector<std::size_t>& hits) const;

  std::vector<Vec3> m_points;
  // An implicit tree over m_order: the node of range [lo, hi) is the point at mid = (lo + hi) / 2, which
  // splits along m_dir[mid]; the left subtree is [lo, mid), the right [mid + 1, hi).
  std::vector<std::size_t> m_order;
  std::vector<std::uint8_t> m_dir;
};

}  // namespace freeflight::grid
