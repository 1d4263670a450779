#include "overset_cases.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "case/case.hpp"
#include "flow/gas.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::verification {

namespace fs = std::filesystem;

coupling::FlowConfig load_overset_deck(const std::string& name) {
  const deck::Case c = deck::load_case(fs::path(FREEFLIGHT_OVERSET_DIR) / name);
  if (!c.flow) throw std::runtime_error(name + " is not a flow deck");
  return *c.flow;
}

void set_cells(coupling::FlowBlockConfig& b, std::array<int, 3> cells) {
  std::array<int, 3> block = cells;
  switch (b.source) {
    case coupling::BlockSource::box:
      b.box.cells = cells;
      break;
    case coupling::BlockSource::ramp:
      b.ramp.cells = cells;
      break;
    case coupling::BlockSource::wavy_box:
      b.wavy.cells = cells;
      break;
    case coupling::BlockSource::cylinder_ogrid:
      b.cylinder.cells = cells;
      block[0] = cells[0] / b.cylinder.blocks;
      break;
    default:
      throw std::runtime_error("set_cells: not a generated block");
  }
  for (flow::BoundaryRegion& r : b.boundaries) r.cells = IndexBox{{0, 0, 0}, block};
}

fs::path case_dir(const std::string& tag) { return fs::current_path() / ("overset_" + tag); }

coupling::FlowResult run_case(const coupling::FlowConfig& cfg, const std::string& tag, const RunOptions& o) {
  coupling::RunContext ctx;
  ctx.output_dir = case_dir(tag);
  if (!o.keep_dir) fs::remove_all(ctx.output_dir);
  fs::create_directories(ctx.output_dir);
  ctx.quiet = true;
  ctx.restart_from = o.restart_from;
  if (o.progress) ctx.progress = o.progress;
  return coupling::run_flow(cfg, ctx);
}

IblankCount count_iblank(const flow::FlowBlock& fb) {
  IblankCount c;
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    const int b = iblank_of(fb, i, j, k);
    if (b == grid::iblank_active) ++c.active;
    if (b == grid::iblank_fringe) ++c.receivers;
    if (b == grid::iblank_hole) ++c.holes;
  });
  return c;
}

flow::FlowBlock composite(const flow::FlowBlock& background, const flow::FlowBlock& patch,
                          const grid::BoxParams& box) {
  flow::FlowBlock out = background;
  const std::array<int, 3> n = box.cells;
  const double lo[3] = {box.lo.x, box.lo.y, box.lo.z};
  const double h[3] = {(box.hi.x - box.lo.x) / n[0], (box.hi.y - box.lo.y) / n[1],
                       (box.hi.z - box.lo.z) / n[2]};
  for_each_index(background.grid.cell_box(), [&](int i, int j, int k) {
    if (iblank_of(background, i, j, k) == grid::iblank_active) return;
    const Vec3 c = background.metrics.centroid(i, j, k);
    const double x[3] = {c.x, c.y, c.z};
    int base[3];
    double t[3];
    for (int d = 0; d < 3; ++d) {
      // Cell-centre coordinate: centre m sits at lo + (m + 1/2) h.
      const double s = std::clamp((x[d] - lo[d]) / h[d] - 0.5, 0.0, double(n[d] - 1));
      base[d] = std::min(int(std::floor(s)), std::max(n[d] - 2, 0));
      t[d] = n[d] > 1 ? s - base[d] : 0.0;
    }
    Vec5 q{};
    for (int cc = 0; cc < 2; ++cc)
      for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a) {
          const double w = (a ? t[0] : 1 - t[0]) * (b ? t[1] : 1 - t[1]) * (cc ? t[2] : 1 - t[2]);
          if (w == 0.0) continue;
          const Vec5 v = flow::get5(patch.q, base[0] + a, base[1] + b, base[2] + cc);
          for (int e = 0; e < 5; ++e) q[e] += w * v[e];
        }
    flow::put5(out.q, i, j, k, q);
  });
  return out;
}

std::map<double, double> wall_cp(const coupling::FlowResult& r, std::span<const std::size_t> blocks,
                                 double gamma, double mach, const Vec3& centre) {
  std::map<double, double> cp;
  const double p_inf = 1.0 / gamma, q_inf = 0.5 * mach * mach;
  for (const std::size_t b : blocks) {
    const flow::FlowBlock& fb = r.blocks.at(b);
    for (int i = 0; i < fb.cells()[0]; ++i) {
      const Vec5 w = flow::to_primitive(flow::get5(fb.q, i, 0, 0), gamma);
      const Vec3 c = fb.metrics.centroid(i, 0, 0) - centre;
      cp[std::atan2(c.y, c.x)] = (w[4] - p_inf) / q_inf;
    }
  }
  return cp;
}

double cp_at(const std::map<double, double>& cp, double t) {
  if (cp.empty()) throw std::runtime_error("cp_at: no wall cells");
  const auto hi = cp.lower_bound(t);
  // The neighbours across the seam at +-pi: shift by 2 pi.
  const std::pair<double, double> up = hi == cp.end()
                                           ? std::pair{cp.begin()->first + 2 * M_PI, cp.begin()->second}
                                           : std::pair{hi->first, hi->second};
  const auto below = hi == cp.begin() ? std::prev(cp.end()) : std::prev(hi);
  const std::pair<double, double> lo{below->first - (hi == cp.begin() ? 2 * M_PI : 0.0), below->second};
  const auto [t1, c1] = up;
  const auto [t0, c0] = lo;
  if (t1 == t0) return c1;
  return c0 + (c1 - c0) * (t - t0) / (t1 - t0);
}

double max_cp_difference(const std::map<double, double>& a, const std::map<double, double>& b) {
  double d = 0.0;
  for (const auto& [t, c] : a) d = std::max(d, std::abs(c - cp_at(b, t)));
  return d;
}

double rms_cp_difference(const std::map<double, double>& a, const std::map<double, double>& b) {
  double s = 0.0;
  for (const auto& [t, c] : a) s += std::pow(c - cp_at(b, t), 2);
  return a.empty() ? 0.0 : std::sqrt(s / double(a.size()));
}

}  // namespace freeflight::verification
