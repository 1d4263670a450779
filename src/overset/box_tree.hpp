#pragma once
// A bounding-volume hierarchy over axis-aligned boxes (triangles of a body surface, cells of a donor
// grid): built once by median splits, refitted (same topology, new boxes) when the boxes move, queried
// for the boxes that contain a point or overlap a box. Nodes in one array, children adjacent.

#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "overset/solid_body.hpp"

namespace freeflight::overset {

class BoxTree {
 public:
  BoxTree() = default;
  explicit BoxTree(std::span<const Box3> boxes, int leaf_size = 4);
  void refit(std::span<const Box3> boxes);  // the same boxes (count and ids), moved

  // f(id) for every box containing p (boundary included), in no particular order; f returns true to stop.
  template <class F>
  void for_each_containing(const Vec3& p, F&& f) const;
  // f(id) for every box overlapping b; f returns true to stop.
  template <class F>
  void for_each_overlapping(const Box3& b, F&& f) const;

  const Box3& bounds() const { return m_nodes.empty() ? m_empty : m_nodes[0].box; }
  bool empty() const { return m_nodes.empty(); }

 private:
  struct Node {
    Box3 box;
    int first = 0;  // leaf: first index into m_ids; inner: index of the left child (right = first + 1)
    int count = 0;  // leaf: number of ids; inner: 0
  };
  std::vector<Node> m_nodes;
  std::vector<int> m_ids;
  std::vector<Box3> m_boxes;  // the boxes in m_ids order, so that leaves test each box, not only their union
  Box3 m_empty;

  // The traversal of both queries: f(id) for every box with hit(box), nodes pruned by hit(node box).
  template <class Hit, class F>
  void visit(Hit&& hit, F&& f) const;
};

inline bool overlaps(const Box3& a, const Box3& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
         b.lo.z <= a.hi.z;
}

// Implementation of the templates: an explicit stack (no recursion in the hot path).
template <class Hit, class F>
void BoxTree::visit(Hit&& hit, F&& f) const {
  if (m_nodes.empty()) return;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = m_nodes[std::size_t(stack[--top])];
    if (!hit(n.box)) continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i)
        if (hit(m_boxes[std::size_t(i)]) && f(m_ids[std::size_t(i)])) return;
    } else {
      stack[top++] = n.first;
      stack[top++] = n.first + 1;
    }
  }
}

template <class F>
void BoxTree::for_each_containing(const Vec3& p, F&& f) const {
  visit([&](const Box3& box) { return box.contains(p); }, f);
}

template <class F>
void BoxTree::for_each_overlapping(const Box3& b, F&& f) const {
  visit([&](const Box3& box) { return overlaps(box, b); }, f);
}

}  // namespace freeflight::overset
