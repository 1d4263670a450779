#include "case/memory_estimate.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include "flow/block_pose.hpp"
#include "flow/flow_block.hpp"
#include "grid/generators.hpp"

namespace freeflight::deck {

namespace {

// Per array of a block: its layout relative to the block's cells (a face or vertex array has one more
// point in a direction) and the bytes each point of that layout holds.
struct ArrayShape {
  std::array<int, 3> extra{0, 0, 0};
  int ghosts = 0;
  double bytes_per_point = 0.0;
};

template <class T>
ArrayShape shape_of(const GhostedArray<T>& a, const std::array<int, 3>& cells) {
  const ArrayLayout& l = a.layout();
  return {{l.n[0] - cells[0], l.n[1] - cells[1], l.n[2] - cells[2]},
          l.ghosts,
          double(a.storage().size() * sizeof(T)) / double(l.stride_comp())};
}

// A per-point vector laid out by `l` (the operator's blocks).
template <class T>
ArrayShape shape_of(const LargeVector<T>& v, const ArrayLayout& l, const std::array<int, 3>& cells) {
  return {{l.n[0] - cells[0], l.n[1] - cells[1], l.n[2] - cells[2]},
          l.ghosts,
          double(v.size() * sizeof(T)) / double(l.stride_comp())};
}

// The small block the shapes are measured on.
constexpr std::array<int, 3> measured_cells{3, 4, 5};
flow::FlowBlock measured_block() {
  grid::BoxParams p;
  p.cells = measured_cells;
  flow::FlowBlock fb;
  fb.grid = grid::make_box(p);
  flow::initialise_block(fb, Vec5{1.0, 0.5, 0.0, 0.0, 1.0 / 1.4}, 1.4);
  return fb;
}

// The arrays of a real, initialised block, measured once. Every array member of flow::FlowBlock is
// listed here (a new one must be added; the unit test compares with a block's actual storage).
std::vector<ArrayShape> measured_shapes() {
  const flow::FlowBlock fb = measured_block();
  const std::array<int, 3> n = measured_cells;
  std::vector<ArrayShape> s = {shape_of(fb.grid.vertices(), n),
                               shape_of(fb.grid.iblank(), n),
                               shape_of(fb.metrics.volume, n),
                               shape_of(fb.metrics.cell_centroid, n),
                               shape_of(fb.vertices0, n),
                               shape_of(fb.grid_velocity, n),
                               shape_of(fb.q, n),
                               shape_of(fb.w, n),
                               shape_of(fb.q_n, n),
                               shape_of(fb.q_nm1, n),
                               shape_of(fb.res, n),
                               shape_of(fb.rhs, n),
                               shape_of(fb.dq, n),
                               shape_of(fb.dt, n),
                               shape_of(fb.diag, fb.diag_cells, n)};
  for (int d = 0; d < 3; ++d) {
    s.push_back(shape_of(fb.metrics.face_area[std::size_t(d)], n));
    s.push_back(shape_of(fb.gflux[std::size_t(d)], n));
    s.push_back(shape_of(fb.face_flux[std::size_t(d)], n));
    s.push_back(shape_of(fb.jac_plus[std::size_t(d)], fb.jac_faces[std::size_t(d)], n));
    s.push_back(shape_of(fb.jac_minus[std::size_t(d)], fb.jac_faces[std::size_t(d)], n));
  }
  // A checkpoint copies two time levels of Q (5 components each) out of one block at a time.
  s.push_back({{0, 0, 0}, grid::block_ghosts, 2.0 * 5.0 * sizeof(double)});
  return s;
}

// What a turning block keeps besides (flow::RigidReference), measured on one turned.
std::vector<ArrayShape> measured_turning_shapes() {
  flow::FlowBlock fb = measured_block();
  flow::GridPose turned;
  turned.omega = {0.0, 0.0, 1.0};
  flow::set_grid_pose(fb, turned);
  const std::array<int, 3> n = measured_cells;
  const grid::BlockMetrics& m = fb.reference->metrics;
  std::vector<ArrayShape> s = {shape_of(m.volume, n), shape_of(m.cell_centroid, n)};
  for (int d = 0; d < 3; ++d) {
    s.push_back(shape_of(m.face_area[std::size_t(d)], n));
    s.push_back(shape_of(fb.reference->face_moment[std::size_t(d)], n));
  }
  return s;
}

double bytes_of(const std::vector<ArrayShape>& shapes, const std::array<int, 3>& cells) {
  double bytes = 0.0;
  for (const ArrayShape& s : shapes) {
    double points = 1.0;
    for (int d = 0; d < 3; ++d)
      points *= double(cells[std::size_t(d)] + s.extra[std::size_t(d)] + 2 * s.ghosts);
    bytes += points * s.bytes_per_point;
  }
  return bytes;
}

}  // namespace

double flow_block_bytes(const std::array<int, 3>& cells, bool turns) {
  static const std::vector<ArrayShape> shapes = measured_shapes();
  static const std::vector<ArrayShape> turning = measured_turning_shapes();
  return bytes_of(shapes, cells) + (turns ? bytes_of(turning, cells) : 0.0);
}

std::optional<double> physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::nullopt;
  return double(pages) * double(page);
}

std::string human_bytes(double bytes) {
  if (bytes >= 1024.0 * 1024.0 * 1024.0) return fmt::format("{:.3g} GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return fmt::format("{:.3g} MiB", bytes / (1024.0 * 1024.0));
}

}  // namespace freeflight::deck
