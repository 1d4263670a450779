#pragma once
// Roe flux-difference splitting in moving-grid form with Harten's entropy fix:
//   F = (F(W_L) + F(W_R)) / 2 - |A~ - a_t I| (Q_R - Q_L) / 2,
// |A~ - a_t I| from the Roe-averaged state with eigenvalues |U~|, |U~ + a~|, |U~ - a~|, U~ relative to the
// grid. The Roe average of velocities is linear and a~ is invariant under a change of frame, so the scheme is
// Galilean invariant (a test).

#include "flow/face_flux.hpp"
#include "flow/schemes.hpp"

namespace freeflight::flow {

inline double harten_abs(double lambda, double delta) {
  const double l = std::abs(lambda);
  return (l >= delta) ? l : 0.5 * (lambda * lambda + delta * delta) / delta;
}

inline Vec5 roe_flux(const Vec5& wl, const Vec5& wr, const Face& f, const FluxParams& prm) {
  const double gamma = prm.gamma;
  const double area = norm(f.S);
  // A face collapsed to a line (a polar axis) has no area and passes no flux: no 0 / 0.
  const double inv_area = area > 0.0 ? 1.0 / area : 0.0;
  const Vec3 n = f.S * inv_area;
  const double at = f.g * inv_area;
  const Vec5 fl = ale_flux(wl, f, gamma);
  const Vec5 fr = ale_flux(wr, f, gamma);

  const double sl = std::sqrt(wl[p_rho]), sr = std::sqrt(wr[p_rho]);
  const double wgt_l = sl / (sl + sr), wgt_r = 1.0 - wgt_l;
  const Vec3 v{wgt_l * wl[p_u] + wgt_r * wr[p_u], wgt_l * wl[p_v] + wgt_r * wr[p_v],
               wgt_l * wl[p_w] + wgt_r * wr[p_w]};
  const double h = wgt_l * total_enthalpy(wl, gamma) + wgt_r * total_enthalpy(wr, gamma);
  const double a2 = (gamma - 1.0) * (h - 0.5 * dot(v, v));
  const double a = std::sqrt(a2 > 0.0 ? a2 : 1e-300);
  const Eigen e(v, h, a, n, gamma);
  const double u = e.un - at;
  const double delta = prm.entropy_fix * a;
  const double l1 = harten_abs(u, delta), l4 = harten_abs(u + a, delta), l5 = harten_abs(u - a, delta);

  const Vec5 dq = to_conserved(wr, gamma) - to_conserved(wl, gamma);
  const Vec5 diss = e.apply(l1, l4, l5, dq, area);
  Vec5 out{};
  for (int c = 0; c < 5; ++c) out[c] = 0.5 * (fl[c] + fr[c] - diss[c]);
  return out;
}

}  // namespace freeflight::flow
