#include "flow/surface_loads.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "flow/gas.hpp"
#include "flow/grid_motion.hpp"
#include "flow/wall_faces.hpp"

namespace freeflight::flow {

void accumulate_wall_loads(const FlowBlock& fb, double p_ref, std::span<const Vec3> moment_points,
                           std::span<WallLoads> per_body) {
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
    if (f.body < 0) return;
    const std::size_t b = std::size_t(f.body);
    const std::array<Vec3, 4> v = face_vertices(fb, f);
    const Vec3 m = face_moment(v[0], v[1], v[2], v[3]);  // along the layout's S
    const Vec3 first_moment = f.high ? -m : m;           // integral of x x n dA, n into the fluid
    const double dp = f.w[p_p] - p_ref;
    WallLoads& l = per_body[b];
    l.force -= dp * f.s_into_fluid;
    l.moment -= dp * (first_moment - cross(moment_points[b], f.s_into_fluid));
    l.area += norm(f.s_into_fluid);
  });
}

}  // namespace freeflight::flow
