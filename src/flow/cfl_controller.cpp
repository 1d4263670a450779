#include "flow/cfl_controller.hpp"

#include <algorithm>

namespace freeflight::flow {

double cfl_after_good_step(const CflSettings& s, double cfl, double residual, double previous) {
  if (!s.enabled || !(previous > 0.0)) return cfl;
  if (residual < previous) return std::max(cfl, std::min(cfl * s.growth, s.max));
  if (residual > s.rise_limit * previous) return std::max(cfl * s.cut, s.min);
  return cfl;
}

std::optional<double> cfl_after_failed_step(const CflSettings& s, double cfl) {
  const double next = cfl * s.cut;
  if (!s.enabled || next < s.min) return std::nullopt;
  return next;
}

}  // namespace freeflight::flow
