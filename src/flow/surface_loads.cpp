#include "flow/surface_loads.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

#include "flow/gas.hpp"
#include "flow/grid_motion.hpp"
#include "flow/wall_faces.hpp"

namespace freeflight::flow {

void accumulate_wall_loads(const FlowBlock& fb, double p_ref, std::span<const Vec3> moment_points,
                           std::span<WallLoads> per_body, WallPressure pressure) {
  if (moment_points.size() != per_body.size())
    throw std::invalid_argument(
        fmt::format("wall loads: {} moment points for {} bodies", moment_points.size(), per_body.size()));
  for (const BoundaryRegion& r : fb.boundaries)
    if (r.kind == BcKind::tangent_wall && r.body >= 0 && std::size_t(r.body) >= per_body.size())
      throw std::invalid_argument(
          fmt::format("wall loads: a wall region of block '{}' is tagged with body {} "
                      "of {}",
                      fb.grid.name(), r.body, per_body.size()));
  for_each_wall_face(fb, [&](const WallFace& f) {
    if (!counts_in_loads(f)) return;
    const std::size_t b = std::size_t(f.body);
    const std::array<Vec3, 4> v = face_vertices(fb, f);
    const Vec3 m = face_moment(v[0], v[1], v[2], v[3]);  // along the layout's S
    const Vec3 first_moment = f.high ? -m : m;           // integral of x x n dA, n into the fluid
    const double area2 = dot(f.s_into_fluid, f.s_into_fluid);
    double p_wall = f.w[p_p];
    Vec3 shear{};  // the wall flux's momentum along the wall (applied at the face centroid)
    if (pressure == WallPressure::wall_flux) {
      // The flux runs towards increasing index: into the fluid on a low side, out of it on a high side.
      const GhostedArray<double>& ff = fb.face_flux[f.dir];
      const double sign = f.high ? -1.0 : 1.0;
      const Vec3 push =
          sign * Vec3{ff(f.face[0], f.face[1], f.face[2], 1), ff(f.face[0], f.face[1], f.face[2], 2),
                      ff(f.face[0], f.face[1], f.face[2], 3)};
      p_wall = dot(push, f.s_into_fluid) / area2;
      shear = push - p_wall * f.s_into_fluid;
    }
    const double dp = p_wall - p_ref;
    WallLoads& l = per_body[b];
    l.force -= dp * f.s_into_fluid + shear;
    l.moment -= dp * (first_moment - cross(moment_points[b], f.s_into_fluid)) +
                cross(f.centroid - moment_points[b], shear);
    l.area += std::sqrt(area2);
  });
}

}  // namespace freeflight::flow
