#include "flow/output_fields.hpp"

#include <cmath>

#include "flow/gas.hpp"

namespace freeflight::flow {

const std::vector<std::string>& output_names() {
  static const std::vector<std::string> names = {"density",
                                                 "pressure",
                                                 "velocity_x",
                                                 "velocity_y",
                                                 "velocity_z",
                                                 "velocity_relative_x",
                                                 "velocity_relative_y",
                                                 "velocity_relative_z",
                                                 "mach_relative",
                                                 "energy_relative",
                                                 "mach"};
  return names;
}

GhostedArray<double> output_fields(const FlowBlock& fb, double gamma, const Vec3& frame_velocity) {
  GhostedArray<double> out(fb.cells(), fb.w.layout().ghosts, out_count, 0.0);
  for_each_index(fb.w.layout().interior().grown(1), [&](int i, int j, int k) {
    const Vec5 w = get5(fb.w, i, j, k);
    const Vec3 v = velocity_of(w);
    const Vec3 vr = v - frame_velocity;
    const double a = std::sqrt(gamma * w[p_p] / w[p_rho]);
    out(i, j, k, out_density) = w[p_rho];
    out(i, j, k, out_pressure) = w[p_p];
    for (int d = 0; d < 3; ++d) {
      out(i, j, k, out_velocity + d) = v[d];
      out(i, j, k, out_velocity_relative + d) = vr[d];
    }
    out(i, j, k, out_mach_relative) = norm(vr) / a;
    out(i, j, k, out_energy_relative) = w[p_p] / (gamma - 1.0) + 0.5 * w[p_rho] * dot(vr, vr);
    out(i, j, k, out_mach) = norm(v) / a;
  });
  return out;
}

}  // namespace freeflight::flow
