#include "field_compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace freeflight::regression {

FieldComparison compare_fields(const SolutionFile& run, const SolutionFile& reference, const Tolerance& tol,
                               const std::vector<std::vector<bool>>& skip) {
  if (run.blocks.size() != reference.blocks.size())
    throw InputError(
        fmt::format("the run has {} blocks, the reference {}", run.blocks.size(), reference.blocks.size()));
  if (!skip.empty() && skip.size() != reference.blocks.size())
    throw InputError("the hole mask does not have the reference's blocks");
  const int nv = reference.blocks.empty() ? 0 : reference.blocks[0].variables;
  for (std::size_t b = 0; b < run.blocks.size(); ++b) {
    const SolutionBlock& a = run.blocks[b];
    const SolutionBlock& r = reference.blocks[b];
    if (a.dims != r.dims || a.variables != r.variables || r.variables != nv)
      throw InputError(fmt::format(
          "block {}: the run has {} x {} x {} points of {} variables, the reference "
          "{} x {} x {} of {}",
          b + 1, a.dims[0], a.dims[1], a.dims[2], a.variables, r.dims[0], r.dims[1], r.dims[2], r.variables));
    if (!skip.empty() && skip[b].size() != r.points())
      throw InputError(fmt::format("block {}: the hole mask does not have the block's points", b + 1));
  }
  FieldComparison c;
  c.reference_max.assign(std::size_t(nv), 0.0);
  c.largest_error.assign(std::size_t(nv), 0.0);
  for (std::size_t b = 0; b < reference.blocks.size(); ++b)
    for (int v = 0; v < nv; ++v)
      for (std::size_t m = 0; m < reference.blocks[b].points(); ++m)
        if (skip.empty() || !skip[b][m])
          c.reference_max[std::size_t(v)] =
              std::max(c.reference_max[std::size_t(v)], std::abs(reference.blocks[b].at(v, m)));

  // The conserved state (5 variables): the three momentum components share one scale, the largest of
  // the three - a component's round-off is relative to the momentum, not to itself (w of a
  // two-dimensional flow is zero, and would otherwise be allowed no round-off at all).
  std::vector<double> scale = c.reference_max;
  if (nv == 5) scale[1] = scale[2] = scale[3] = std::max({scale[1], scale[2], scale[3]});
  c.scale = scale;
  for (std::size_t b = 0; b < reference.blocks.size(); ++b) {
    const SolutionBlock& a = run.blocks[b];
    const SolutionBlock& r = reference.blocks[b];
    for (int v = 0; v < nv; ++v) {
      const double atol_v = tol.atol * scale[std::size_t(v)];
      for (std::size_t m = 0; m < r.points(); ++m) {
        if (!skip.empty() && skip[b][m]) continue;
        const double x = a.at(v, m), y = r.at(v, m);
        const double err = std::abs(x - y);
        const double allowed = atol_v + tol.rtol * std::abs(y);
        ++c.compared;
        double& largest = c.largest_error[std::size_t(v)];
        if (!(err <= largest)) largest = std::isnan(largest) ? largest : err;
        // Written so that a NaN on either side fails (every comparison with NaN is false).
        const bool ok = err <= allowed;
        double ratio = 0.0;
        if (!ok)
          ratio =
              allowed > 0.0 && std::isfinite(err) ? err / allowed : std::numeric_limits<double>::infinity();
        else if (allowed > 0.0)
          ratio = err / allowed;
        if (!ok) ++c.failed;
        if (c.worst.block < 0 || ratio > c.worst.ratio) {
          const std::size_t ni = std::size_t(r.dims[0]), nj = std::size_t(r.dims[1]);
          c.worst = {int(b), {int(m % ni), int((m / ni) % nj), int(m / (ni * nj))}, v, x, y, ratio};
        }
      }
    }
  }
  c.pass = c.failed == 0;
  return c;
}

std::string describe(const FieldComparison& c, const std::vector<std::string>& variable_names) {
  if (c.worst.block < 0) return "FAIL: no point compared";
  const WorstPoint& w = c.worst;
  const std::string name = std::size_t(w.variable) < variable_names.size()
                               ? variable_names[std::size_t(w.variable)]
                               : fmt::format("variable {}", w.variable + 1);
  return fmt::format(
      "{} fields: {} of {} values outside the tolerance; worst: block {} (i, j, k) = ({}, {}, {}) {}: run "
      "{:.17g}, reference {:.17g}, |difference| / allowed = {:.3g}",
      c.pass ? "PASS" : "FAIL", c.failed, c.compared, w.block + 1, w.ijk[0] + 1, w.ijk[1] + 1, w.ijk[2] + 1,
      name, w.run, w.reference, w.ratio);
}

}  // namespace freeflight::regression
