#include "overset/box_tree.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

namespace freeflight::overset {

namespace {

Vec3 centre(const Box3& b) { return 0.5 * (b.lo + b.hi); }

}  // namespace

// Median splits halve the id range at every level, so the depth is about log2(n / leaf_size): far below
// the 64-entry stack of the queries for any grid that fits in memory. Ranges are split by index (not by
// value), so equal centres cannot make a level empty.
BoxTree::BoxTree(std::span<const Box3> boxes, int leaf_size) {
  if (boxes.empty()) return;
  if (leaf_size < 1) leaf_size = 1;
  const int n = int(boxes.size());
  m_ids.resize(std::size_t(n));
  std::vector<Vec3> centres(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    m_ids[std::size_t(i)] = i;
    centres[std::size_t(i)] = centre(boxes[std::size_t(i)]);
  }
  m_nodes.reserve(std::size_t(2 * (n / leaf_size + 1)));
  m_nodes.push_back({});

  // Explicit work list of (node, lo, hi, depth): no recursion.
  struct Job {
    int node, lo, hi, depth;
  };
  std::vector<Job> jobs{{0, 0, n, 0}};
  while (!jobs.empty()) {
    const Job job = jobs.back();
    jobs.pop_back();
    Box3 box, cbox;  // of the boxes; of their centres
    for (int i = job.lo; i < job.hi; ++i) {
      const int id = m_ids[std::size_t(i)];
      box.include(boxes[std::size_t(id)]);
      cbox.include(centres[std::size_t(id)]);
    }
    m_nodes[std::size_t(job.node)].box = box;
    if (job.hi - job.lo <= leaf_size) {
      m_nodes[std::size_t(job.node)].first = job.lo;
      m_nodes[std::size_t(job.node)].count = job.hi - job.lo;
      continue;
    }
    if (job.depth >= 58) throw std::logic_error("BoxTree: depth limit reached");
    const Vec3 ext = cbox.hi - cbox.lo;
    const int axis = (ext.x >= ext.y && ext.x >= ext.z) ? 0 : (ext.y >= ext.z ? 1 : 2);
    const int mid = job.lo + (job.hi - job.lo) / 2;
    std::nth_element(m_ids.begin() + job.lo, m_ids.begin() + mid, m_ids.begin() + job.hi, [&](int a, int b) {
      const double ca = centres[std::size_t(a)][axis], cb = centres[std::size_t(b)][axis];
      return ca < cb || (ca == cb && a < b);
    });
    const int left = int(m_nodes.size());
    m_nodes.push_back({});
    m_nodes.push_back({});
    m_nodes[std::size_t(job.node)].first = left;
    m_nodes[std::size_t(job.node)].count = 0;
    jobs.push_back({left + 1, mid, job.hi, job.depth + 1});
    jobs.push_back({left, job.lo, mid, job.depth + 1});
  }
  m_boxes.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) m_boxes[std::size_t(i)] = boxes[std::size_t(m_ids[std::size_t(i)])];
}

// Children always have larger indices than their parent (they are appended after it), so one backward
// sweep refits every node from already refitted children.
void BoxTree::refit(std::span<const Box3> boxes) {
  if (boxes.size() != m_ids.size()) throw std::invalid_argument("BoxTree::refit: box count changed");
  for (std::size_t k = m_nodes.size(); k-- > 0;) {
    Node& node = m_nodes[k];
    Box3 box;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        m_boxes[std::size_t(i)] = boxes[std::size_t(m_ids[std::size_t(i)])];
        box.include(m_boxes[std::size_t(i)]);
      }
    } else {
      box = m_nodes[std::size_t(node.first)].box;
      box.include(m_nodes[std::size_t(node.first + 1)].box);
    }
    node.box = box;
  }
}

}  // namespace freeflight::overset
