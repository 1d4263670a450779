#pragma once
// Roe flux-difference splitting in moving-grid form with Harten's entropy fix:
//   F = (F(W_L) + F(W_R)) / 2 - |A~ - a_t I| (Q_R - Q_L) / 2,
// |A~ - a_t I| from the Roe-averaged state with eigenvalues |U~|, |U~ + a~|, |U~ - a~|, U~ relative to the
// grid. The Roe average of velocities is linear and a~ is invariant under a change of frame, so the scheme is
// Galilean invariant (a test).
//
// Roe's linearisation is not positively conservative: across two strong rarefactions (a flow turning
// around a base corner at supersonic speed, Einfeldt's 1-2-3 problem) its intermediate states have
// negative pressure or density, and so does the update. Where the face's linearised intermediate states
//   p* = (p_L + p_R) / 2 - rho~ a~ (U_R - U_L) / 2,
//   rho*_L = rho_L + (dp - rho~ a~ dU) / (2 a~^2),   rho*_R = rho_R - (dp + rho~ a~ dU) / (2 a~^2)
// are not all positive, the face takes HLLE's flux with Einfeldt's wave speeds
//   S_L = min(U_L - a_L, U~ - a~),  S_R = max(U_R + a_R, U~ + a~)
// (B. Einfeldt et al., J. Comput. Phys. 92, 1991), which keeps them positive. Elsewhere it is Roe's to the
// bit. FluxParams::positivity_fallback turns it off.

#include "flow/face_flux.hpp"
#include "flow/lanes.hpp"
#include "flow/schemes.hpp"

namespace freeflight::flow {

// Harten's |lambda| with the entropy fix below delta.
template <class T>
inline T harten_abs_of(const T& lambda, const T& delta) {
  const T l = abs_of(lambda);
  return select(l >= delta, l, 0.5 * (lambda * lambda + delta * delta) / delta);
}
inline double harten_abs(double lambda, double delta) { return harten_abs_of<double>(lambda, delta); }

// The Roe flux of the face states wl[5], wr[5] (primitive) through the face (sx, sy, sz, g), over any
// value type (flow/lanes.hpp: one face, or a register of faces), into out[5].
template <class T>
inline void roe_flux_of(const T wl[5], const T wr[5], const T& sx, const T& sy, const T& sz, const T& g,
                        const FluxParams& prm, T out[5]) {
  const double gamma = prm.gamma;
  const T area = sqrt_of(sx * sx + sy * sy + sz * sz);
  // A face collapsed to a line (a polar axis) has no area and passes no flux: no 0 / 0.
  const T inv_area = select(area > 0.0, 1.0 / area, T(0.0));
  const T nx = sx * inv_area, ny = sy * inv_area, nz = sz * inv_area;
  const T at = g * inv_area;
  T fl[5], fr[5];
  ale_flux_of<T>(wl, sx, sy, sz, g, gamma, fl);
  ale_flux_of<T>(wr, sx, sy, sz, g, gamma, fr);

  const T sl = sqrt_of(wl[p_rho]), sr = sqrt_of(wr[p_rho]);
  const T wgt_l = sl / (sl + sr), wgt_r = 1.0 - wgt_l;
  const T vx = wgt_l * wl[p_u] + wgt_r * wr[p_u], vy = wgt_l * wl[p_v] + wgt_r * wr[p_v],
          vz = wgt_l * wl[p_w] + wgt_r * wr[p_w];
  const T h = wgt_l * total_enthalpy_of<T>(wl, gamma) + wgt_r * total_enthalpy_of<T>(wr, gamma);
  const T a2 = (gamma - 1.0) * (h - 0.5 * (vx * vx + vy * vy + vz * vz));
  const T a = sqrt_of(select(a2 > 0.0, a2, T(1e-300)));
  const EigenOf<T> e(vx, vy, vz, h, a, nx, ny, nz, gamma);
  const T u = e.un - at;
  const T delta = prm.entropy_fix * a;
  const T l1 = harten_abs_of<T>(u, delta), l4 = harten_abs_of<T>(u + a, delta),
          l5 = harten_abs_of<T>(u - a, delta);

  // Q_R - Q_L.
  T ql[5], qr[5], dq[5], diss[5];
  to_conserved_of<T>(wl, gamma, ql);
  to_conserved_of<T>(wr, gamma, qr);
  for (int c = 0; c < 5; ++c) dq[c] = qr[c] - ql[c];
  e.apply_to(l1, l4, l5, dq, area, diss);
  for (int c = 0; c < 5; ++c) out[c] = 0.5 * (fl[c] + fr[c] - diss[c]);
  if (!prm.positivity_fallback) return;

  const T unl = wl[p_u] * nx + wl[p_v] * ny + wl[p_w] * nz - at;
  const T unr = wr[p_u] * nx + wr[p_v] * ny + wr[p_w] * nz - at;
  const T rho_a = sl * sr * a;  // rho~ a~
  const T dp = wr[p_p] - wl[p_p], du = unr - unl;
  const T p_star = 0.5 * (wl[p_p] + wr[p_p]) - 0.5 * rho_a * du;
  const T inv_2a2 = 0.5 / (a * a);
  const T rho_l_star = wl[p_rho] + (dp - rho_a * du) * inv_2a2;
  const T rho_r_star = wr[p_rho] - (dp + rho_a * du) * inv_2a2;
  const auto not_positive = p_star <= 0.0 || rho_l_star <= 0.0 || rho_r_star <= 0.0;
  if (!any_lane(not_positive)) return;
  const T s_l = min_of(min_of(unl - sound_speed_of<T>(wl, gamma), u - a), T(0.0));
  const T s_r = max_of(max_of(unr + sound_speed_of<T>(wr, gamma), u + a), T(0.0));
  const T inv_span = 1.0 / (s_r - s_l);  // s_r - s_l >= a~ + a~ > 0
  for (int c = 0; c < 5; ++c) {
    const T hlle = (s_r * fl[c] - s_l * fr[c] + s_r * s_l * area * dq[c]) * inv_span;
    out[c] = select(not_positive, hlle, out[c]);
  }
}

inline Vec5 roe_flux(const Vec5& wl, const Vec5& wr, const Face& f, const FluxParams& prm) {
  Vec5 out;
  roe_flux_of<double>(wl.data(), wr.data(), f.S.x, f.S.y, f.S.z, f.g, prm, out.data());
  return out;
}

}  // namespace freeflight::flow
