#include "coupling/body_loads.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "core/constants.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {

namespace {
constexpr std::size_t per_entry = 7;  // force (3), moment (3), area
}

std::vector<flow::WallLoads> reduce_body_loads(const FlowBlockSet& set, std::size_t bodies, double p_ref,
                                               std::span<const Vec3> moment_points,
                                               flow::WallPressure pressure) {
  const parallel::BlockDistribution& d = set.distribution;
  const std::size_t np = d.blocks();
  std::vector<double> table(np * bodies * per_entry, 0.0);
  std::vector<flow::WallLoads> piece(bodies);
  for (std::size_t i = 0; i < set.local.size() && i < d.local.size(); ++i) {
    std::fill(piece.begin(), piece.end(), flow::WallLoads{});
    flow::accumulate_wall_loads(set.local[i], p_ref, moment_points, piece, pressure);
    for (std::size_t b = 0; b < bodies; ++b) {
      double* e = &table[(d.local[i] * bodies + b) * per_entry];
      const flow::WallLoads& l = piece[b];
      const double v[per_entry] = {l.force.x,  l.force.y,  l.force.z, l.moment.x,
                                   l.moment.y, l.moment.z, l.area};
      std::copy(std::begin(v), std::end(v), e);
    }
  }
  if (d.ranks > 1) parallel::merge_disjoint(table);
  std::vector<flow::WallLoads> out(bodies);
  for (std::size_t p = 0; p < np; ++p)
    for (std::size_t b = 0; b < bodies; ++b) {
      const double* e = &table[(p * bodies + b) * per_entry];
      out[b] += flow::WallLoads{{e[0], e[1], e[2]}, {e[3], e[4], e[5]}, e[6]};
    }
  return out;
}

ForceMoment to_body_axes(const ForceMoment& c_axes, const Mat3& body_to_c) {
  const Mat3 rt = transpose(body_to_c);
  return {rt * c_axes.force, rt * c_axes.moment};
}

ForceMoment load_coefficients(const ForceMoment& loads, double mach_ref, double reference_area,
                              double reference_length) {
  const double q = 0.5 * mach_ref * mach_ref;
  if (!(q > 0.0) || !(reference_area > 0.0) || !(reference_length > 0.0))
    throw std::invalid_argument(
        fmt::format("load coefficients: reference Mach {}, area {}, length {}: each must "
                    "be positive",
                    mach_ref, reference_area, reference_length));
  const double f = 1.0 / (q * reference_area);
  return {f * loads.force, f / reference_length * loads.moment};
}

ForceMoment dimensional_loads(const ForceMoment& loads, const ReferenceScales& scales, LoadUnits units) {
  if (!scales.dimensional) return loads;
  double f = scales.force(), m = scales.moment();
  if (units == LoadUnits::imperial) {
    f /= constants::pound_force;
    m /= constants::pound_force * constants::foot;
  }
  return {f * loads.force, m * loads.moment};
}

const char* force_unit(const ReferenceScales& scales, LoadUnits units) {
  if (!scales.dimensional) return "";
  return units == LoadUnits::imperial ? "lbf" : "N";
}

const char* moment_unit(const ReferenceScales& scales, LoadUnits units) {
  if (!scales.dimensional) return "";
  return units == LoadUnits::imperial ? "ft_lbf" : "N_m";
}

}  // namespace freeflight::coupling
