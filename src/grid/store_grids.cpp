#include "grid/store_grids.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <utility>

#include "core/error.hpp"
#include "grid/metrics.hpp"

namespace freeflight::grid {

namespace {

// f n rounded to the nearest multiple of `multiple`, at least `least` (a multiple of it); 0 stays 0 (a
// count the generator chooses itself).
int scaled_cells(int n, double f, int multiple, int least) {
  if (n == 0) return 0;
  const int m = int(std::lround(f * n / multiple)) * multiple;
  return std::max(m, least);
}

// How far inside the body the fin's root section must lie: the body's wall is the polygon through its
// grid vertices, inside the analytic profile by up to R (1 - cos(pi / around)) (2 % of R for 16 cells
// around), so 5 % of the radius keeps the capped root inside the polygonal body too.
constexpr double root_margin_fraction = 0.05;

// Samples of the section parameter for the embedding checks: the section's points are smooth between the
// edges, and 400 samples resolve a rounded edge of 5 % thickness to well under the margin above.
constexpr int section_samples = 400;

// How far the fin's section at span station s lies outside (> 0) or inside (< 0) the body, at the worst
// sample: the radial distance of the wall point less the body radius at its x (a point beyond the
// profile's ends is outside by its whole radius).
double worst_radial_excess(const FinParams& fin, const BodyProfile& body, double s, bool outermost) {
  const double x0 = profile_start(body), x1 = profile_end(body);
  double worst =
      outermost ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  for (int m = 0; m <= section_samples; ++m) {
    const Vec3 p = fin_surface_point(fin, double(m) / section_samples, s);
    const double r = std::hypot(p.y, p.z);
    const double body_r = (p.x >= x0 && p.x <= x1) ? profile_radius(body, p.x) : 0.0;
    const double excess = r - body_r;
    worst = outermost ? std::max(worst, excess) : std::min(worst, excess);
  }
  return worst;
}

double fin_roll(const FinSetDescription& f, int n) {
  const double spacing = 2.0 * std::numbers::pi / f.count;
  return f.roll_offset + (f.arrangement == FinArrangement::cross ? 0.5 * spacing : 0.0) + spacing * n;
}

// The fin's parameters, its root embedded in the body: root_radius the body radius at the root's
// mid-chord, root_depth (given, or at least a quarter of that radius) deep enough that the whole root
// section lies inside the body by the margin, however the body narrows along the chord (a boattail).
FinParams fin_params(const StoreDescription& d, const FinSetDescription& f, int n, int index) {
  const std::string what = fmt::format("store '{}' fin {}", d.name, n + 1);
  const BodyProfile& body = d.body.profile;
  FinParams p;
  p.planform = f.planform;
  p.section = f.section;
  p.root_le_x = f.root_le_x;
  p.hinge_x = f.hinge_x;
  p.roll = fin_roll(f, n);
  if (f.cant.size() == 1)
    p.cant = f.cant[0];
  else if (!f.cant.empty())
    p.cant = f.cant[std::size_t(n)];
  const double root_te_x = f.root_le_x + f.planform.root_chord;
  if (!(f.root_le_x > profile_start(body)) || !(root_te_x < profile_end(body)))
    throw InputError(
        fmt::format("{}: the root chord x = {:.6g} .. {:.6g} leaves the body (x = {:.6g} .. {:.6g}): it must "
                    "lie on the body",
                    what, f.root_le_x, root_te_x, profile_start(body), profile_end(body)));
  const double mid_x = f.root_le_x + 0.5 * f.planform.root_chord;
  p.root_radius = profile_radius(body, mid_x);
  if (!(p.root_radius > 0.0))
    throw InputError(
        fmt::format("{}: the body radius at the root's mid-chord x = {:.6g} is zero", what, mid_x));
  p.tip_cap = f.tip_cap;
  p.outer_distance = f.outer_distance > 0.0 ? f.outer_distance : f.planform.root_chord / 3.0;
  p.tip_extension = f.tip_extension > 0.0 ? f.tip_extension : p.outer_distance;
  p.chord_cells = f.chord_cells;
  p.normal_cells = f.normal_cells;
  p.span_cells = f.span_cells;
  p.tip_cells = f.tip_cells;
  p.wall_spacing = f.wall_spacing;
  p.name = fmt::format("{}.fin{}", d.name, n + 1);
  p.index = index;

  if (worst_radial_excess(p, body, p.planform.span, false) <= 0.0)
    throw InputError(fmt::format("{}: the tip (span {:.6g} from the root radius {:.6g}) lies inside the body",
                                 what, p.planform.span, p.root_radius));
  const double margin = root_margin_fraction * p.root_radius;
  if (f.root_depth > 0.0) {
    p.root_depth = f.root_depth;
    const double excess = worst_radial_excess(p, body, -p.root_depth, true);
    if (excess > -margin)
      throw InputError(fmt::format(
          "{}: root_depth {:.6g} leaves the root section {:.3g} from the body's wall (it must lie "
          "{:.3g} inside, 5 % of the root radius): give a deeper root, or 0 for automatic",
          what, f.root_depth, excess, margin));
  } else {
    // Deeper by the worst excess each time: the root plane moves inward by as much, and the section's x
    // range shifts (sweep, taper) by a fraction of that, so this converges in a few steps.
    p.root_depth = 0.25 * p.root_radius;
    for (int it = 0;; ++it) {
      const double excess = worst_radial_excess(p, body, -p.root_depth, true) + margin;
      if (excess <= 0.0) break;
      p.root_depth += std::max(excess, 0.01 * p.root_radius);
      if (it == 50 || !(p.root_depth < 0.9 * p.root_radius))
        throw InputError(fmt::format(
            "{}: no root depth puts the root section inside the body (the body narrows too fast under the "
            "root chord x = {:.6g} .. {:.6g}): move the fin forward or shorten its root chord",
            what, f.root_le_x, root_te_x));
    }
  }
  return p;
}

void check_description(const StoreDescription& d) {
  const std::string what = fmt::format("store '{}'", d.name);
  if (d.name.empty()) throw InputError("store: the name is empty");
  check_profile(d.body.profile, what + " body");
  if (!(d.interface_spacing >= 0.0) || !(d.background_spacing >= 0.0))
    throw InputError(fmt::format("{}: interface spacing {} and background spacing {} must not be negative",
                                 what, d.interface_spacing, d.background_spacing));
  if (!d.fins) return;
  const FinSetDescription& f = *d.fins;
  if (f.count < 1) throw InputError(fmt::format("{}: fins count {} (need at least 1)", what, f.count));
  if (f.cant.size() > 1 && f.cant.size() != std::size_t(f.count))
    throw InputError(fmt::format("{}: {} fin cant angles for {} fins (give one, or one per fin)", what,
                                 f.cant.size(), f.count));
  if (!(f.planform.root_chord > 0.0) || !(f.planform.tip_chord > 0.0) || !(f.planform.span > 0.0))
    throw InputError(fmt::format("{}: fin root chord {}, tip chord {} and span {} must be positive", what,
                                 f.planform.root_chord, f.planform.tip_chord, f.planform.span));
  if (!(f.root_depth >= 0.0) || !(f.tip_cap >= 0.0) || !(f.outer_distance >= 0.0) ||
      !(f.tip_extension >= 0.0) || !(f.wall_spacing >= 0.0))
    throw InputError(fmt::format(
        "{}: fin root_depth, tip_cap, outer_distance, tip_extension and wall_spacing must not be negative",
        what));
  check_section(f.section, what + " fin section");
}

// The largest edge of the body grid's outer boundary (jmax): the interface mesh's default spacing, so the
// interface is nowhere coarser than the body grid where they overlap.
double largest_outer_edge(std::span<const GeneratedBlock> body) {
  double h = 0.0;
  for (const GeneratedBlock& g : body) {
    const StructuredBlock& b = g.grid;
    const auto n = b.cells();
    const int j = n[1];
    for (int k = 0; k <= n[2]; ++k)
      for (int i = 0; i <= n[0]; ++i) {
        if (i < n[0]) h = std::max(h, norm(b.vertex(i + 1, j, k) - b.vertex(i, j, k)));
        if (k < n[2]) h = std::max(h, norm(b.vertex(i, j, k + 1) - b.vertex(i, j, k)));
      }
  }
  return h;
}

void grow_box(const StructuredBlock& b, Vec3& lo, Vec3& hi) {
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    const Vec3 v = b.vertex(i, j, k);
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], v[d]);
      hi[d] = std::max(hi[d], v[d]);
    }
  });
}

void check_block(const GeneratedBlock& g) {
  check_face_roles(g);
  validate_geometry(g.grid);
}

}  // namespace

double refinement_factor(GridResolution r) {
  switch (r) {
    case GridResolution::ci:
      return 0.5;
    case GridResolution::coarse:
      return 1.0;
    case GridResolution::medium:
      return 1.5;
    case GridResolution::fine:
      return 2.25;
  }
  return 1.0;
}

StoreDescription at_resolution(const StoreDescription& description) {
  StoreDescription d = description;
  const double f = refinement_factor(description.resolution);
  d.resolution = GridResolution::coarse;  // applied: at_resolution(at_resolution(d)) == at_resolution(d)
  BodyOfRevolutionParams& b = d.body;
  b.axial_cells = scaled_cells(b.axial_cells, f, 1, 4);
  // With radial_cells 0 the count follows from the growth ratio: f times as many cells of the same total
  // growth is the ratio to the power 1 / f.
  if (b.radial_cells == 0 && b.growth_ratio > 1.0) b.growth_ratio = std::pow(b.growth_ratio, 1.0 / f);
  b.radial_cells = scaled_cells(b.radial_cells, f, 1, 2);
  b.around_cells = scaled_cells(b.around_cells, f, b.topology == RevolutionTopology::quadrants ? 4 : 1, 4);
  b.wall_spacing /= f;
  b.surface_spacing /= f;
  if (d.fins) {
    FinSetDescription& fin = *d.fins;
    fin.chord_cells = scaled_cells(fin.chord_cells, f, 2, 8);
    fin.normal_cells = scaled_cells(fin.normal_cells, f, 1, 2);
    fin.span_cells = scaled_cells(fin.span_cells, f, 1, 2);
    fin.tip_cells = scaled_cells(fin.tip_cells, f, 1, 1);
    fin.wall_spacing /= f;
  }
  d.interface_spacing /= f;
  d.background_spacing /= f;
  return d;
}

StoreGrids make_store_grids(const StoreDescription& description, int first_index) {
  check_description(description);
  const StoreDescription d = at_resolution(description);
  StoreGrids out;

  BodyOfRevolutionParams body = d.body;
  body.name = d.name + ".body";
  body.first_index = first_index;
  if (d.interface_mesh) body.outer_role = FaceRole::overset;
  out.blocks = make_body_of_revolution(body);
  const std::size_t body_blocks = out.blocks.size();

  if (d.fins) {
    for (int n = 0; n < d.fins->count; ++n) {
      const FinParams p = fin_params(d, *d.fins, n, first_index + int(out.blocks.size()));
      GeneratedBlock g = make_fin_grid(p);
      g.component = GridComponent::fin;
      g.fin = n;
      out.blocks.push_back(std::move(g));
      out.hinges.push_back(fin_hinge(p));
    }
  }

  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const GeneratedBlock& g : out.blocks) grow_box(g.grid, lo, hi);

  if (d.interface_mesh) {
    const double h =
        d.interface_spacing > 0.0
            ? d.interface_spacing
            : largest_outer_edge(std::span<const GeneratedBlock>(out.blocks.data(), body_blocks));
    const double background = d.background_spacing > 0.0 ? d.background_spacing : 2.0 * h;
    InterfaceMeshParams ip = size_interface_mesh(lo, hi, h, background);
    ip.name = d.name + ".interface";
    ip.index = first_index + int(out.blocks.size());
    out.blocks.push_back(make_interface_mesh(ip));
    out.interface_spacing = h;
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner{(c & 1) ? ip.hi.x : ip.lo.x, (c & 2) ? ip.hi.y : ip.lo.y,
                        (c & 4) ? ip.hi.z : ip.lo.z};
      out.interface_radius = std::max(out.interface_radius, norm(corner - d.cg));
    }
    grow_box(out.blocks.back().grid, lo, hi);
  }
  out.lo = lo;
  out.hi = hi;
  for (const GeneratedBlock& g : out.blocks) check_block(g);
  return out;
}

}  // namespace freeflight::grid
