#pragma once
// Pitch derivatives of a flat plate in two-dimensional supersonic flow, from linearised potential theory
// at low reduced frequency (the first-order term of the frequency expansion of Garrick & Rubinow, "Flutter
// and oscillating air-force calculations for an airfoil in two-dimensional supersonic flow", NACA Report
// 846, 1946; also Bisplinghoff, Ashley & Halfman, "Aeroelasticity", 1955, §6-9), and the high-Mach limit
// of first-order piston theory (Lighthill 1953; Ashley & Zartarian, J. Aeronaut. Sci. 23(12), 1956).
//
// The plate of chord c pitches by alpha(t) (nose up) about the point at x = h c from its leading edge, in
// a stream of Mach M (beta = sqrt(M^2 - 1)). The upper surface's pressure coefficient to first order in
// the frequency, from the simple-wave solution and its O(omega) correction of the linearised unsteady
// potential equation  beta^2 phi_xx - phi_yy + (2 M^2 / U) phi_xt = 0,  is
//     Cp_u(x) = (2 / beta) w(x) / U  -  (2 / beta^3) (1 / U^2) int_0^x w_t dx',
// with w = -U alpha - alpha_dot (x - h c) the plate's upwash; the lower surface has the opposite sign.
// The moment about the pivot (nose up positive), C_m = M / (q c^2), is then
//     C_m = C_m_alpha alpha + C_m_damping (alpha_dot c / U),
//     C_m_alpha   = (4 / beta) (h - 1/2),
//     C_m_damping = C_m_q + C_m_alpha_dot = -(4 / beta) (1/3 - h + h^2) + (4 / beta^3) (1/3 - h / 2),
// (per alpha_dot c / U; twice these per q c / (2 U)). At the leading edge (h = 0) the damping is
// -(4/3) (M^2 - 2) / beta^3: a plate pitching about its leading edge is damped only above M = sqrt 2.
// Piston theory is the M -> infinity form of the same: 4 / beta -> 4 / M and the beta^-3 term dropped.

#include <cmath>

namespace freeflight::verification {

struct PitchDerivatives {
  double cm_alpha = 0.0;    // per rad
  double cm_damping = 0.0;  // C_m_q + C_m_alpha_dot, per (alpha_dot c / U)
};

inline PitchDerivatives flat_plate_linear_theory(double mach, double pivot_fraction) {
  const double b = std::sqrt(mach * mach - 1.0), h = pivot_fraction;
  return {4.0 / b * (h - 0.5),
          -4.0 / b * (1.0 / 3.0 - h + h * h) + 4.0 / (b * b * b) * (1.0 / 3.0 - h / 2.0)};
}

inline PitchDerivatives flat_plate_piston_theory(double mach, double pivot_fraction) {
  const double h = pivot_fraction;
  return {4.0 / mach * (h - 0.5), -4.0 / mach * (1.0 / 3.0 - h + h * h)};
}

}  // namespace freeflight::verification
