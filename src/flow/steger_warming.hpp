#pragma once
// Steger-Warming flux-vector splitting in moving-grid form, and the first-order Steger-Warming flux
// Jacobians of the implicit operator (thesis §2.1.2). Both come from one place, SplitEigenOf:
//   A+-(Q) = R diag(l+-) R^-1 . A,  l = U, U + a, U - a relative to the grid, l+- = (l +- |l|) / 2,
//   F+-(Q) = A+-(Q) Q  (the Euler flux is homogeneous of degree one in Q, also on a moving grid),
//   F = F+(Q_L) + F-(Q_R).
// A+ + A- is the exact ALE Jacobian dF/dQ; A+ Q reproduces the split flux the residual uses.

#include "flow/face_flux.hpp"
#include "flow/lanes.hpp"
#include "flow/schemes.hpp"

namespace freeflight::flow {

// The split of one state w[5] at one face (S, g): the area, the eigen-structure and the normal velocity
// relative to the grid, over any value type (flow/lanes.hpp). Built in place (the eigen-structure is 22
// values: no copy of it on a hot path).
template <class T>
struct SplitEigenOf {
  T area;
  T inv_area;  // 0 on a collapsed face (polar axis): all zero
  EigenOf<T> e;
  T u;  // relative normal velocity

  SplitEigenOf(const T w[5], const T& sx, const T& sy, const T& sz, const T& g, double gamma)
      : area(sqrt_of(sx * sx + sy * sy + sz * sz)),
        inv_area(select(area > 0.0, 1.0 / area, T(0.0))),
        e(w[p_u], w[p_v], w[p_w], total_enthalpy_of<T>(w, gamma), sound_speed_of<T>(w, gamma), sx * inv_area,
          sy * inv_area, sz * inv_area, gamma),
        u(e.un - g * inv_area) {}
};

template <class T>
inline T plus_part_of(const T& l) {
  return 0.5 * (l + abs_of(l));
}
template <class T>
inline T minus_part_of(const T& l) {
  return 0.5 * (l - abs_of(l));
}
inline double plus_part(double l) { return plus_part_of(l); }
inline double minus_part(double l) { return minus_part_of(l); }

// F+ (Sign = +1) or F- (Sign = -1) of the state w[5] through the face (sx, sy, sz, g), over any value
// type (flow/lanes.hpp), into out[5].
template <int Sign, class T>
inline void sw_split_flux_of(const T w[5], const T& sx, const T& sy, const T& sz, const T& g, double gamma,
                             T out[5]) {
  const SplitEigenOf<T> s(w, sx, sy, sz, g, gamma);
  T q[5];
  to_conserved_of<T>(w, gamma, q);
  const T a = s.e.a;
  const auto part = [](const T& l) { return Sign > 0 ? plus_part_of(l) : minus_part_of(l); };
  s.e.apply_to(part(s.u), part(s.u + a), part(s.u - a), q, s.area, out);
}

// F+(W_L) + F-(W_R), over any value type, into out[5].
template <class T>
inline void steger_warming_flux_of(const T wl[5], const T wr[5], const T& sx, const T& sy, const T& sz,
                                   const T& g, const FluxParams& prm, T out[5]) {
  T fp[5], fm[5];
  sw_split_flux_of<+1, T>(wl, sx, sy, sz, g, prm.gamma, fp);
  sw_split_flux_of<-1, T>(wr, sx, sy, sz, g, prm.gamma, fm);
  for (int c = 0; c < 5; ++c) out[c] = fp[c] + fm[c];
}

// F+ (sign = +1) or F- (sign = -1) of one state.
inline Vec5 sw_split_flux(const Vec5& w, const Face& f, double gamma, int sign) {
  Vec5 out;
  if (sign > 0)
    sw_split_flux_of<+1, double>(w.data(), f.S.x, f.S.y, f.S.z, f.g, gamma, out.data());
  else
    sw_split_flux_of<-1, double>(w.data(), f.S.x, f.S.y, f.S.z, f.g, gamma, out.data());
  return out;
}

inline Vec5 steger_warming_flux(const Vec5& wl, const Vec5& wr, const Face& f, const FluxParams& prm) {
  Vec5 out;
  steger_warming_flux_of<double>(wl.data(), wr.data(), f.S.x, f.S.y, f.S.z, f.g, prm, out.data());
  return out;
}

// A+ (Sign = +1) or A- (Sign = -1) at the primitive state w[5], times the face area, over any value type
// (flow/lanes.hpp: one face or a register of faces), column-major into m[c][r] = entry (r, c):
// l1 I + (l4 - l1) r+ l+^T + (l5 - l1) r- l-^T (flow/face_flux.hpp EigenOf) entry by entry.
template <int Sign, class T>
inline void sw_jacobian_of(const T w[5], const T& sx, const T& sy, const T& sz, const T& g, double gamma,
                           T m[5][5]) {
  const SplitEigenOf<T> s(w, sx, sy, sz, g, gamma);
  const EigenOf<T>& e = s.e;
  const auto part = [](const T& l) { return Sign > 0 ? plus_part_of(l) : minus_part_of(l); };
  const T l1 = part(s.u), l4 = part(s.u + e.a), l5 = part(s.u - e.a);
  const T d4 = s.area * (l4 - l1), d5 = s.area * (l5 - l1), dl = s.area * l1;
  for (int r = 0; r < 5; ++r) {
    const T ur = d4 * e.rp[r], vr = d5 * e.rm[r];
    for (int c = 0; c < 5; ++c) m[c][r] = ur * e.lp[c] + vr * e.lm[c];
    m[r][r] += dl;
  }
}

// A+ at the state w (sign = +1) or A- (sign = -1), times the face area.
inline Block5 sw_jacobian(const Vec5& w, const Face& f, double gamma, int sign) {
  double m[5][5];
  if (sign > 0)
    sw_jacobian_of<+1, double>(w.data(), f.S.x, f.S.y, f.S.z, f.g, gamma, m);
  else
    sw_jacobian_of<-1, double>(w.data(), f.S.x, f.S.y, f.S.z, f.g, gamma, m);
  Block5 b;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) b.a[r][c] = m[c][r];
  return b;
}

// Spectral radius (|U| + a) A of the face (S, g), for local time steps, over any value type: a is the
// cell's sound speed, formed once for all its faces.
template <class T>
inline T spectral_radius_of(const T w[5], const T& a, const T& sx, const T& sy, const T& sz, const T& g) {
  const T area = sqrt_of(sx * sx + sy * sy + sz * sz);
  const T u = (w[p_u] * sx + w[p_v] * sy + w[p_w] * sz - g) / area;
  return select(area > T(0.0), (abs_of(u) + a) * area, T(0.0));  // 0 on a collapsed face (polar axis)
}

}  // namespace freeflight::flow
