#pragma once
// MUSCL reconstruction of primitive variables to a face, in index space (the stencil of two cells on each
// side that the two ghost layers serve). Slopes limited per component:
//  - van Albada (smooth, differentiable: steady residuals converge to round-off),
//  - minmod,
//  - first order (no slope).

#include "core/block5.hpp"
#include "flow/gas.hpp"
#include "flow/lanes.hpp"
#include "flow/schemes.hpp"

namespace freeflight::flow {

// van Albada's epsilon: below differences of ~sqrt(epsilon) = 1e-2 (the variables are O(1)
// non-dimensional) the slope tends smoothly to the central one, so smooth regions keep second order and
// tiny free-stream fluctuations do not flip the limiter (a tiny epsilon, 1e-12, made the ramp residual
// stall at 1e-2 by limit cycles); shocks (differences O(0.1-1)) are limited as usual.
inline constexpr double van_albada_epsilon = 1e-4;

// The limited slope of one component from its backward and forward differences, the limiter fixed at
// compile time (the kernels are instantiated per limiter: no switch per face). Over any value type
// (flow/lanes.hpp: one face or a register of faces).
template <Limiter L, class T>
inline T limited_slope(const T& dm, const T& dp) {
  if constexpr (L == Limiter::van_albada) {
    // The smooth form (as in CFL3D): differentiable everywhere, which lets steady residuals converge to
    // machine zero where a clipped limiter chatters; near an extremum it returns a small slope of the
    // sign of the sum.
    return (dm * (dp * dp + van_albada_epsilon) + dp * (dm * dm + van_albada_epsilon)) /
           (dm * dm + dp * dp + 2.0 * van_albada_epsilon);
  } else if constexpr (L == Limiter::minmod) {
    const T m = select(abs_of(dm) < abs_of(dp), dm, dp);
    return select(dm * dp <= 0.0, T(0.0), m);
  } else {
    return T(0.0);
  }
}

// The state at the face on the high side of cell `c`, from cells m (= c - 1), c, p (= c + 1); for the
// state on the low side of a cell pass its neighbours in reverse order.
// Over any value type, into r[5].
template <Limiter L, class T>
inline void reconstruct_of(const T m[5], const T c[5], const T p[5], T r[5]) {
  for (int q = 0; q < 5; ++q) {
    if constexpr (L == Limiter::first_order)
      r[q] = c[q];
    else
      r[q] = c[q] + 0.5 * limited_slope<L>(c[q] - m[q], p[q] - c[q]);
  }
}
template <Limiter L>
inline Vec5 reconstruct(const Vec5& m, const Vec5& c, const Vec5& p) {
  Vec5 r;
  reconstruct_of<L, double>(m.data(), c.data(), p.data(), r.data());
  return r;
}

// The states either side of the face between cells wl and wr, from the four cells across it (wll, wl |
// wr, wrr): MUSCL, or first order where either MUSCL state would leave physics.
template <Limiter L, class T>
inline void muscl_face_states(const T wll[5], const T wl[5], const T wr[5], const T wrr[5], T left[5],
                              T right[5]) {
  reconstruct_of<L, T>(wll, wl, wr, left);
  reconstruct_of<L, T>(wrr, wr, wl, right);
  const auto physical = left[p_rho] > 0.0 && left[p_p] > 0.0 && right[p_rho] > 0.0 && right[p_p] > 0.0;
  for (int c = 0; c < 5; ++c) {
    left[c] = select(physical, left[c], wl[c]);
    right[c] = select(physical, right[c], wr[c]);
  }
}

// The same with the limiter chosen at run time (tests, callers outside the hot loops).
inline double limited_slope(double dm, double dp, Limiter lim) {
  switch (lim) {
    case Limiter::van_albada:
      return limited_slope<Limiter::van_albada>(dm, dp);
    case Limiter::minmod:
      return limited_slope<Limiter::minmod>(dm, dp);
    case Limiter::first_order:
      return 0.0;
  }
  return 0.0;
}
inline Vec5 reconstruct(const Vec5& m, const Vec5& c, const Vec5& p, Limiter lim) {
  switch (lim) {
    case Limiter::van_albada:
      return reconstruct<Limiter::van_albada>(m, c, p);
    case Limiter::minmod:
      return reconstruct<Limiter::minmod>(m, c, p);
    case Limiter::first_order:
      return c;
  }
  return c;
}

}  // namespace freeflight::flow
