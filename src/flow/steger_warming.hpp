#pragma once
// Steger-Warming flux-vector splitting in moving-grid form, and the first-order Steger-Warming flux
// Jacobians of the implicit operator (thesis §2.1.2). Both come from one place, Eigen::apply / matrix:
//   A+-(Q) = R diag(l+-) R^-1 . A,  l = U, U + a, U - a relative to the grid, l+- = (l +- |l|) / 2,
//   F+-(Q) = A+-(Q) Q  (the Euler flux is homogeneous of degree one in Q, also on a moving grid),
//   F = F+(Q_L) + F-(Q_R).
// A+ + A- is the exact ALE Jacobian dF/dQ; A+ Q reproduces the split flux the residual uses.

#include "flow/block5f.hpp"
#include "flow/face_flux.hpp"
#include "flow/schemes.hpp"

namespace freeflight::flow {

struct SplitEigen {
  Eigen e;
  double area;
  double u;  // relative normal velocity
};

// What the split of one state needs at any face: velocity, total enthalpy, sound speed (computed once per
// cell when several faces use the same state).
struct SplitState {
  Vec3 V;
  double H = 0.0, a = 0.0;
};
inline SplitState split_state(const Vec5& w, double gamma) {
  return {velocity_of(w), total_enthalpy(w, gamma), sound_speed(w, gamma)};
}

inline SplitEigen split_eigen(const SplitState& st, const Face& f, double gamma) {
  const double area = norm(f.S);
  const double inv_area = area > 0.0 ? 1.0 / area : 0.0;  // a collapsed face (polar axis): all zero
  const Vec3 n = f.S * inv_area;
  Eigen e(st.V, st.H, st.a, n, gamma);
  const double u = e.un - f.g * inv_area;
  return {e, area, u};
}
inline SplitEigen split_eigen(const Vec5& w, const Face& f, double gamma) {
  return split_eigen(split_state(w, gamma), f, gamma);
}

inline double plus_part(double l) { return 0.5 * (l + std::abs(l)); }
inline double minus_part(double l) { return 0.5 * (l - std::abs(l)); }

// F+ (sign = +1) or F- (sign = -1) of one state.
inline Vec5 sw_split_flux(const Vec5& w, const Face& f, double gamma, int sign) {
  const SplitEigen s = split_eigen(w, f, gamma);
  const Vec5 q = to_conserved(w, gamma);
  const double a = s.e.a;
  if (sign > 0) return s.e.apply(plus_part(s.u), plus_part(s.u + a), plus_part(s.u - a), q, s.area);
  return s.e.apply(minus_part(s.u), minus_part(s.u + a), minus_part(s.u - a), q, s.area);
}

inline Vec5 steger_warming_flux(const Vec5& wl, const Vec5& wr, const Face& f, const FluxParams& prm) {
  return sw_split_flux(wl, f, prm.gamma, +1) + sw_split_flux(wr, f, prm.gamma, -1);
}

// A+ at the state w (sign = +1) or A- (sign = -1), times the face area.
inline Block5 sw_jacobian(const SplitState& st, const Face& f, double gamma, int sign) {
  const SplitEigen s = split_eigen(st, f, gamma);
  const double a = s.e.a;
  if (sign > 0) return s.e.matrix(plus_part(s.u), plus_part(s.u + a), plus_part(s.u - a), s.area);
  return s.e.matrix(minus_part(s.u), minus_part(s.u + a), minus_part(s.u - a), s.area);
}

inline Block5 sw_jacobian(const Vec5& w, const Face& f, double gamma, int sign) {
  return sw_jacobian(split_state(w, gamma), f, gamma, sign);
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 stays inside the (inlined) function
// sw_jacobian rounded to single precision, as the implicit operator stores it. The same products in the
// same order as Eigen::matrix, d4 rp_r lp_c + d5 rm_r lm_c, but a column at a time: rows 0-3 as one
// packed vector (a quarter of the scalar multiplies, adds and conversions), row 4 scalar.
inline Block5f sw_jacobian_single(const SplitState& st, const Face& f, double gamma, int sign) {
  const SplitEigen s = split_eigen(st, f, gamma);
  const double a = s.e.a;
  const double l1 = sign > 0 ? plus_part(s.u) : minus_part(s.u);
  const double l4 = sign > 0 ? plus_part(s.u + a) : minus_part(s.u + a);
  const double l5 = sign > 0 ? plus_part(s.u - a) : minus_part(s.u - a);
  const double d4 = s.area * (l4 - l1), d5 = s.area * (l5 - l1), dl = s.area * l1;
  const Eigen& e = s.e;
  const Double4 u = {d4 * e.rp[0], d4 * e.rp[1], d4 * e.rp[2], d4 * e.rp[3]};
  const Double4 v = {d5 * e.rm[0], d5 * e.rm[1], d5 * e.rm[2], d5 * e.rm[3]};
  const double u4 = d4 * e.rp[4], v4 = d5 * e.rm[4];
  Block5f m;
  for (int c = 0; c < 5; ++c) {
    // + dl on the diagonal entry as a vector add (x + 0 = x), not an element insert.
    const Double4 diag = {c == 0 ? dl : 0.0, c == 1 ? dl : 0.0, c == 2 ? dl : 0.0, c == 3 ? dl : 0.0};
    const Double4 col = u * e.lp[c] + v * e.lm[c] + diag;
    double row4 = u4 * e.lp[c] + v4 * e.lm[c];
    if (c == 4) row4 += dl;
    const Float4 top = __builtin_convertvector(col, Float4);
    std::memcpy(m.col[c], &top, sizeof top);
    m.col[c][4] = static_cast<float>(row4);
  }
  return m;
}
#pragma GCC diagnostic pop
inline Block5f sw_jacobian_single(const Vec5& w, const Face& f, double gamma, int sign) {
  return sw_jacobian_single(split_state(w, gamma), f, gamma, sign);
}

// Spectral radius (|U| + a) A of the face, for local time steps.
inline double spectral_radius(const Vec5& w, const Face& f, double gamma) {
  const double area = norm(f.S);
  if (!(area > 0.0)) return 0.0;  // a collapsed face (polar axis)
  const double u = (w[p_u] * f.S.x + w[p_v] * f.S.y + w[p_w] * f.S.z - f.g) / area;
  return (std::abs(u) + sound_speed(w, gamma)) * area;
}

}  // namespace freeflight::flow
