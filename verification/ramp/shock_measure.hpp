#pragma once
// Measuring the oblique shock of the compression-ramp solution (thesis §3.2) from the cell values, the
// way the OpenFOAM peer's tools/shock.py does (verification/peers/openfoam-ramp/README.md):
//  - shock position on horizontal lines y = 0.2 ... 0.7: where the field first crosses the mid value
//    (f1 + f2) / 2 coming from upstream, f1 the free stream and f2 the median of the samples 0.06 ... 0.16
//    downstream of the exact shock on that line; the lines stay clear of the corner (the shock is not yet
//    straight there) and of the top, which the shock leaves at x = 0.99;
//  - beta from a line through the points of y = 0.3 and 0.6, from a least-squares line x = a y + b
//    through all lines, and from a least-squares line through the corner;
//  - M2 and p2/p1: volume-weighted means over the cells between ramp and shock, 19 deg < polar angle <
//    beta - 6 deg and 0.25 < r < 0.9 (the uniform region, clear of the shock, the corner and the top).
// A line is sampled at the cell-centre columns of the ramp grid (grid lines of constant i are vertical):
// in each column the value at height y is interpolated linearly in j between the two centres around y,
// and the crossing is interpolated linearly between columns.

#include <array>
#include <filesystem>
#include <vector>

#include "flow/flow_block.hpp"

namespace freeflight::verification {

// The exact weak oblique shock (reference table verification/reference/oblique_shock/).
struct ObliqueShock {
  double mach1 = 0.0, theta_deg = 0.0;
  double beta_deg = 0.0, mach2 = 0.0, p2_p1 = 0.0;
};

// The weak root of the theta-beta-M relation, by bisection (NACA Report 1135 eq. 138, 148, 132).
ObliqueShock oblique_shock_weak(double mach1, double theta_deg, double gamma);
// The row of the reference CSV for (mach1, theta_deg); throws when there is none.
ObliqueShock oblique_shock_from_table(const std::filesystem::path& csv, double mach1, double theta_deg);

// Which field locates the shock: the Mach number relative to the grid, or the pressure (the peer's).
enum class ShockField { mach_relative, pressure };

struct ShockPoint {
  double y = 0.0, x = 0.0;
  double plateau = 0.0;  // f2 / f1 on that line
};

struct RampMeasurement {
  std::vector<ShockPoint> points;
  double beta_two_line = 0.0;  // deg, through the points of y = 0.3 and 0.6
  double x0_two_line = 0.0;    // where that line meets y = 0 (the corner is x = 0)
  double beta_lsq = 0.0;       // deg, least squares through all points
  double x0_lsq = 0.0;
  double beta_corner = 0.0;  // deg, least squares through the corner
  double mach2 = 0.0;        // relative Mach, region mean
  double p2_p1 = 0.0;        // region mean
  double mach2_min = 0.0, mach2_max = 0.0;
  int region_cells = 0;
};

// Lines y = 0.2, 0.3, ..., 0.7 on the mid-span k plane of the first block (a ramp grid with the corner at
// the origin). `mach1` and `p1` are the upstream relative Mach number and pressure; `exact_beta_deg` only
// places the plateau window.
RampMeasurement measure_ramp(const flow::FlowBlock& fb, double gamma, ShockField field, double mach1,
                             double p1, double exact_beta_deg);

// Largest |M_rel,a - M_rel,b| over all interior cells of two solutions on the same grid.
double max_mach_relative_difference(const flow::FlowBlock& a, const flow::FlowBlock& b, double gamma);

}  // namespace freeflight::verification
