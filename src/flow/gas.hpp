#pragma once
// Perfect gas, non-dimensional (DESIGN.md "Units"): rho* = rho/rho_inf, u* = u/a_inf, p* = p/(rho_inf
// a_inf^2), so the free stream has rho = 1, a = 1, p = 1/gamma. Primitive states W = (rho, u, v, w, p) and
// conserved states Q = (rho, rho u, rho v, rho w, E) are both Vec5; velocities are inertial (DESIGN.md "Flow
// solver").

#include "core/block5.hpp"
#include "core/freestream_direction.hpp"
#include "core/vec3.hpp"
#include "flow/lanes.hpp"

namespace freeflight::flow {

// Indices of the primitive components.
enum Prim : int { p_rho = 0, p_u = 1, p_v = 2, p_w = 3, p_p = 4 };

inline Vec3 velocity_of(const Vec5& w) { return {w[p_u], w[p_v], w[p_w]}; }

// Q -> W. E = p / (gamma - 1) + rho |V|^2 / 2.
inline Vec5 to_primitive(const Vec5& q, double gamma) {
  const double rho = q[0];
  const double inv = 1.0 / rho;
  const double u = q[1] * inv, v = q[2] * inv, w = q[3] * inv;
  const double p = (gamma - 1.0) * (q[4] - 0.5 * rho * (u * u + v * v + w * w));
  return {rho, u, v, w, p};
}

// W -> Q, over any value type (flow/lanes.hpp: one cell or a register of cells).
template <class T>
inline void to_conserved_of(const T w[5], double gamma, T q[5]) {
  const T rho = w[p_rho];
  const T ke = 0.5 * rho * (w[p_u] * w[p_u] + w[p_v] * w[p_v] + w[p_w] * w[p_w]);
  q[0] = rho;
  q[1] = rho * w[p_u];
  q[2] = rho * w[p_v];
  q[3] = rho * w[p_w];
  q[4] = w[p_p] / (gamma - 1.0) + ke;
}
inline Vec5 to_conserved(const Vec5& w, double gamma) {
  Vec5 q;
  to_conserved_of<double>(w.data(), gamma, q.data());
  return q;
}

template <class T>
inline T sound_speed_of(const T w[5], double gamma) {
  return sqrt_of(gamma * w[p_p] / w[p_rho]);
}
inline double sound_speed(const Vec5& w, double gamma) { return sound_speed_of<double>(w.data(), gamma); }

// Total enthalpy H = (E + p) / rho from primitives.
template <class T>
inline T total_enthalpy_of(const T w[5], double gamma) {
  const T v2 = w[p_u] * w[p_u] + w[p_v] * w[p_v] + w[p_w] * w[p_w];
  return gamma / (gamma - 1.0) * w[p_p] / w[p_rho] + 0.5 * v2;
}
inline double total_enthalpy(const Vec5& w, double gamma) {
  return total_enthalpy_of<double>(w.data(), gamma);
}

// The free stream of DESIGN.md: rho = 1, a = 1, speed = Mach, direction from angle of attack alpha and
// sideslip beta (core/freestream_direction.hpp).
inline Vec5 freestream_primitive(double mach, double alpha, double beta, double gamma) {
  const Vec3 d = freestream_direction(alpha, beta);
  return {1.0, mach * d.x, mach * d.y, mach * d.z, 1.0 / gamma};
}

}  // namespace freeflight::flow
