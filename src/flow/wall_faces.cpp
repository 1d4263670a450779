#include "flow/wall_faces.hpp"

#include <cmath>

#include "flow/gas.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::flow {

namespace {
Vec3 vertex(const FlowBlock& fb, const std::array<int, 3>& v) {
  const GhostedArray<double>& x = fb.grid.vertices();
  return {x(v[0], v[1], v[2], 0), x(v[0], v[1], v[2], 1), x(v[0], v[1], v[2], 2)};
}
}  // namespace

double relative_mach(const WallFace& f, double gamma) {
  return norm(velocity_of(f.w) - f.grid_velocity) / sound_speed(f.w, gamma);
}

std::array<Vec3, 4> face_vertices(const FlowBlock& fb, const WallFace& f) {
  const int d1 = (f.dir + 1) % 3, d2 = (f.dir + 2) % 3;
  std::array<int, 3> v1 = f.face, v2 = f.face, v3 = f.face;
  v1[d1] += 1;
  v2[d1] += 1;
  v2[d2] += 1;
  v3[d2] += 1;
  return {vertex(fb, f.face), vertex(fb, v1), vertex(fb, v2), vertex(fb, v3)};
}

WallFace wall_face(const FlowBlock& fb, const BoundaryRegion& r, int i, int j, int k) {
  WallFace f;
  f.dir = side_dir(r.side);
  f.high = side_is_high(r.side);
  f.body = r.body;
  f.cell = {i, j, k};
  f.active = fb.grid.iblank()(i, j, k) == grid::iblank_active;
  f.face = f.cell;
  f.ghost = f.cell;
  if (f.high) f.face[f.dir] += 1;
  f.ghost[f.dir] += f.high ? 1 : -1;
  // S points towards increasing index: into the fluid on a low side, out of it on a high side.
  const Vec3 s = fb.metrics.area(f.dir, f.face[0], f.face[1], f.face[2]);
  f.s_into_fluid = f.high ? -s : s;
  f.centroid = grid::face_centroid(fb.grid.vertices(), f.dir, f.face[0], f.face[1], f.face[2]);
  const Vec5 wi = get5(fb.w, i, j, k), wg = get5(fb.w, f.ghost[0], f.ghost[1], f.ghost[2]);
  for (int c = 0; c < 5; ++c) f.w[c] = 0.5 * (wi[c] + wg[c]);
  const auto xt = [&](const std::array<int, 3>& c) {
    const GhostedArray<double>& g = fb.grid_velocity;
    return Vec3{g(c[0], c[1], c[2], 0), g(c[0], c[1], c[2], 1), g(c[0], c[1], c[2], 2)};
  };
  f.grid_velocity = 0.5 * (xt(f.cell) + xt(f.ghost));
  return f;
}

}  // namespace freeflight::flow
