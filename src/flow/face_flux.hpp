#pragma once
// The moving-grid (ALE) flux through one face and the eigen-structure shared by Roe, Steger-Warming and
// the implicit operator (DESIGN.md "Flow solver"; thesis eq. 3-5 with the typos of eq. 5 corrected).
//
// A face carries its area vector S = A n and its grid flux g = x_t . S (the volume it sweeps per unit
// time). With U = V . n - a_t (velocity relative to the grid), a_t = g / A:
//   F . S = A [rho U, rho u U + p nx, rho v U + p ny, rho w U + p nz, (E + p) U + p a_t]
//         = F_static(Q) . S - g Q,
// so the ALE Jacobian is the static one shifted by -a_t: same eigenvectors, eigenvalues U, U +- a.

#include "core/block5.hpp"
#include "core/vec3.hpp"
#include "flow/gas.hpp"

namespace freeflight::flow {

struct Face {
  Vec3 S;          // area vector, from the lower-index cell to the higher one
  double g = 0.0;  // grid flux x_t . S
};

// Exact ALE flux of one primitive state w[5], over any value type (flow/lanes.hpp: one face or a
// register of faces), into f[5].
template <class T>
inline void ale_flux_of(const T w[5], const T& sx, const T& sy, const T& sz, const T& g, double gamma,
                        T f[5]) {
  const T vs = w[p_u] * sx + w[p_v] * sy + w[p_w] * sz;  // V . S
  const T us = vs - g;                                   // U A
  const T rho = w[p_rho], p = w[p_p];
  const T e = p / (gamma - 1.0) + 0.5 * rho * (w[p_u] * w[p_u] + w[p_v] * w[p_v] + w[p_w] * w[p_w]);
  f[0] = rho * us;
  f[1] = rho * w[p_u] * us + p * sx;
  f[2] = rho * w[p_v] * us + p * sy;
  f[3] = rho * w[p_w] * us + p * sz;
  f[4] = (e + p) * us + p * g;
}
inline Vec5 ale_flux(const Vec5& w, const Face& f, double gamma) {
  Vec5 out;
  ale_flux_of<double>(w.data(), f.S.x, f.S.y, f.S.z, f.g, gamma, out.data());
  return out;
}

// The eigen-structure of the ALE Jacobian at a state given by velocity V, total enthalpy H and sound
// speed a, for the unit normal n: right acoustic eigenvectors r+-, left ones l+- (normalised l.r = 1),
//   r+- = [1, V +- a n, H +- a V.n],
//   l+- = 1/(2a^2) [ (gamma-1)|V|^2/2 -+ a V.n, -(gamma-1) V +- a n, gamma - 1 ],
// so that l+- . dQ = (dp +- rho a dV.n) / (2 a^2). Any matrix R diag(l1, l1, l1, l4, l5) R^-1 equals
//   l1 I + (l4 - l1) r+ l+^T + (l5 - l1) r- l-^T,
// which is how Roe's |A| and Steger-Warming's A+- are formed below, from one routine. Over any value
// type T (flow/lanes.hpp: one face or a register of faces).
template <class T>
struct EigenOf {
  T a;
  T un;  // V . n (inertial)
  T rp[5], rm[5], lp[5], lm[5];

  EigenOf(const T& vx, const T& vy, const T& vz, const T& h, const T& c, const T& nx, const T& ny,
          const T& nz, double gamma)
      : a(c), un(vx * nx + vy * ny + vz * nz) {
    const double gm1 = gamma - 1.0;
    const T q2 = 0.5 * (vx * vx + vy * vy + vz * vz);
    const T inv2a2 = 0.5 / (a * a);
    const T v[3] = {vx, vy, vz}, n[3] = {nx, ny, nz};
    rp[0] = 1.0;
    rm[0] = 1.0;
    lp[0] = inv2a2 * (gm1 * q2 - a * un);
    lm[0] = inv2a2 * (gm1 * q2 + a * un);
    for (int d = 0; d < 3; ++d) {
      rp[1 + d] = v[d] + a * n[d];
      rm[1 + d] = v[d] - a * n[d];
      lp[1 + d] = inv2a2 * (-gm1 * v[d] + a * n[d]);
      lm[1 + d] = inv2a2 * (-gm1 * v[d] - a * n[d]);
    }
    rp[4] = h + a * un;
    rm[4] = h - a * un;
    lp[4] = inv2a2 * gm1;
    lm[4] = inv2a2 * gm1;
  }

  // r = scale * (l1 x + (l4 - l1) r+ (l+ . x) + (l5 - l1) r- (l- . x)).
  void apply_to(const T& l1, const T& l4, const T& l5, const T x[5], const T& scale, T r[5]) const {
    T ap = lp[0] * x[0], am = lm[0] * x[0];
    for (int c = 1; c < 5; ++c) {
      ap += lp[c] * x[c];
      am += lm[c] * x[c];
    }
    ap *= (l4 - l1);
    am *= (l5 - l1);
    for (int c = 0; c < 5; ++c) r[c] = scale * (l1 * x[c] + ap * rp[c] + am * rm[c]);
  }
};

// Galilean shift of a flux: given the flux F_rel of the relative state (V - x_t, static grid, same S),
// returns the flux of the inertial state on the grid moving at x_t (mass, momentum + x_t mass, energy +
// x_t . momentum + |x_t|^2 / 2 mass). Used by tests to check that each scheme is frame-invariant.
inline Vec5 galilean_shift(const Vec5& f_rel, const Vec3& xt) {
  return {f_rel[0], f_rel[1] + xt.x * f_rel[0], f_rel[2] + xt.y * f_rel[0], f_rel[3] + xt.z * f_rel[0],
          f_rel[4] + xt.x * f_rel[1] + xt.y * f_rel[2] + xt.z * f_rel[3] + 0.5 * dot(xt, xt) * f_rel[0]};
}

}  // namespace freeflight::flow
