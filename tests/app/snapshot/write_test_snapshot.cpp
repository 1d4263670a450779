// Writes a small field snapshot with freeflight's own VTK writer (io/vtk_writer.hpp), as a flow run writes
// <stem>_<step>.vtm, so that the plot tests read the real format: tests/app/test_free_flight_plots.py.
//
//     write_test_snapshot OUT.vtm TIME [SURFACE.vtp]
//
// Two blocks, each an axis-aligned box of cubes (the cut polygons are then rectangles of known area):
//   background: x in [-4, 4], y in [-3, 3], z in [-2, 2], cells of 0.5; mach_relative = 0.6 + 0.05 x_c
//     (x_c the cell centre's x); iblank 0 (a hole) where |x_c| < 1, |y_c| < 0.5, |z_c| < 0.5, else 1;
//   store: x in [-1.5, 1.5], y in [-1, 1], z in [-1, 1], cells of 0.25; mach_relative = 0.9, iblank 1
//     except -1 (fringe) on its outer layer of cells.
// mach (inertial) = mach_relative + 0.1 everywhere, density 1, velocity (mach, 0, 0).
// The wall surface (as coupling/flow_surface_output.cpp writes it, four points of its own per quad): the
// closed box x in [-0.5, 0.5], y in [-0.25, 0.25], z in [0, 0.5] (the store's body: on z = 0.25 a
// 1 x 0.5 rectangle) and an open plate, y = 0.3, x in [0.6, 1], z in [0, 0.5] (a fin: on z = 0.25 a
// segment).

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/ghosted_array.hpp"
#include "io/vtk_writer.hpp"

using namespace freeflight;

namespace {

struct Box {
  std::string name;
  std::array<double, 3> lo, hi;
  double h;
  bool background;
};

struct BlockData {
  std::array<int, 3> cells;
  GhostedArray<double> vertices, fields;
  GhostedArray<int> iblank;
};

BlockData make(const Box& b) {
  BlockData d;
  for (int a = 0; a < 3; ++a) d.cells[a] = int(std::lround((b.hi[a] - b.lo[a]) / b.h));
  const std::array<int, 3> nv{d.cells[0] + 1, d.cells[1] + 1, d.cells[2] + 1};
  d.vertices = GhostedArray<double>(nv, 0, 3);
  for (int k = 0; k < nv[2]; ++k)
    for (int j = 0; j < nv[1]; ++j)
      for (int i = 0; i < nv[0]; ++i) {
        d.vertices(i, j, k, 0) = b.lo[0] + i * b.h;
        d.vertices(i, j, k, 1) = b.lo[1] + j * b.h;
        d.vertices(i, j, k, 2) = b.lo[2] + k * b.h;
      }
  d.fields = GhostedArray<double>(d.cells, 0, 6);  // density, velocity (3), mach_relative, mach
  d.iblank = GhostedArray<int>(d.cells, 0, 1, 1);
  for (int k = 0; k < d.cells[2]; ++k)
    for (int j = 0; j < d.cells[1]; ++j)
      for (int i = 0; i < d.cells[0]; ++i) {
        const double x = b.lo[0] + (i + 0.5) * b.h, y = b.lo[1] + (j + 0.5) * b.h,
                     z = b.lo[2] + (k + 0.5) * b.h;
        const double m = b.background ? 0.6 + 0.05 * x : 0.9;
        d.fields(i, j, k, 0) = 1.0;
        d.fields(i, j, k, 1) = m + 0.1;
        d.fields(i, j, k, 4) = m;
        d.fields(i, j, k, 5) = m + 0.1;
        if (b.background && std::abs(x) < 1.0 && std::abs(y) < 0.5 && std::abs(z) < 0.5)
          d.iblank(i, j, k) = 0;
        const bool outer =
            i == 0 || j == 0 || k == 0 || i == d.cells[0] - 1 || j == d.cells[1] - 1 || k == d.cells[2] - 1;
        if (!b.background && outer) d.iblank(i, j, k) = -1;
      }
  return d;
}

// Appends a quad of four new points, counter-clockwise seen from outside.
void add_quad(io::VtkSurface& s, const std::array<std::array<double, 3>, 4>& corners) {
  const auto first = std::int64_t(s.points.size() / 3);
  for (const auto& c : corners) s.points.insert(s.points.end(), c.begin(), c.end());
  for (std::int64_t n = 0; n < 4; ++n) s.quads.push_back(first + n);
}

io::VtkSurface wall_surface() {
  io::VtkSurface s;
  const double x0 = -0.5, x1 = 0.5, y0 = -0.25, y1 = 0.25, z0 = 0.0, z1 = 0.5;
  add_quad(s, {{{x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}}});          // z = z0
  add_quad(s, {{{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}}});          // z = z1
  add_quad(s, {{{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}}});          // y = y0
  add_quad(s, {{{x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}}});          // y = y1
  add_quad(s, {{{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}}});          // x = x0
  add_quad(s, {{{x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}}});          // x = x1
  add_quad(s, {{{0.6, 0.3, z0}, {1.0, 0.3, z0}, {1.0, 0.3, z1}, {0.6, 0.3, z1}}});  // the fin
  s.fields = {{"pressure", 1, std::vector<double>(s.quads.size() / 4, 0.7)}};
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::cerr << "usage: write_test_snapshot OUT.vtm TIME [SURFACE.vtp]\n";
    return 2;
  }
  const std::vector<Box> boxes = {{"background", {-4, -3, -2}, {4, 3, 2}, 0.5, true},
                                  {"store.body", {-1.5, -1, -1}, {1.5, 1, 1}, 0.25, false}};
  std::vector<BlockData> data;
  for (const Box& b : boxes) data.push_back(make(b));
  std::vector<io::VtkBlock> blocks;
  for (std::size_t n = 0; n < boxes.size(); ++n) {
    const BlockData& d = data[n];  // const views: what VtkBlock takes
    const ArrayView<const double> f = d.fields.view();
    io::VtkBlock vb;
    vb.name = boxes[n].name;
    vb.cells = d.cells;
    vb.vertices = d.vertices.view();
    vb.iblank = d.iblank.view();
    vb.fields = {{"density", 1, f, 0}, {"velocity", 3, f, 1}, {"mach_relative", 1, f, 4}, {"mach", 1, f, 5}};
    blocks.push_back(vb);
  }
  io::write_vtk_multiblock(argv[1], blocks, std::atof(argv[2]));
  if (argc == 4) io::write_vtp(argv[3], wall_surface(), std::atof(argv[2]));
  return 0;
}
