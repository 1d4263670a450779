#pragma once
// MUSCL reconstruction of primitive variables to a face, in index space (the stencil of two cells on each
// side that the two ghost layers serve). Slopes limited per component:
//  - van Albada (smooth, differentiable: steady residuals converge to round-off),
//  - minmod,
//  - first order (no slope).

#include "core/block5.hpp"
#include "flow/schemes.hpp"

namespace freeflight::flow {

// van Albada's epsilon: below differences of ~sqrt(epsilon) = 1e-2 (the variables are O(1)
// non-dimensional) the slope tends smoothly to the central one, so smooth regions keep second order and
// tiny free-stream fluctuations do not flip the limiter (a tiny epsilon, 1e-12, made the ramp residual
// stall at 1e-2 by limit cycles); shocks (differences O(0.1-1)) are limited as usual.
inline constexpr double van_albada_epsilon = 1e-4;

inline double limited_slope(double dm, double dp, Limiter lim) {
  switch (lim) {
    case Limiter::van_albada:
      // The smooth form (as in CFL3D): differentiable everywhere, which lets steady residuals converge to
      // machine zero where a clipped limiter chatters; near an extremum it returns a small slope of the
      // sign of the sum.
      return (dm * (dp * dp + van_albada_epsilon) + dp * (dm * dm + van_albada_epsilon)) /
             (dm * dm + dp * dp + 2.0 * van_albada_epsilon);
    case Limiter::minmod:
      if (dm * dp <= 0.0) return 0.0;
      return std::abs(dm) < std::abs(dp) ? dm : dp;
    case Limiter::first_order:
      return 0.0;
  }
  return 0.0;
}

// The state at the face on the high side of cell `c`, from cells m (= c - 1), c, p (= c + 1); for the
// state on the low side of a cell pass its neighbours in reverse order.
inline Vec5 reconstruct(const Vec5& m, const Vec5& c, const Vec5& p, Limiter lim) {
  Vec5 r = c;
  if (lim == Limiter::first_order) return r;
  for (int q = 0; q < 5; ++q) r[q] = c[q] + 0.5 * limited_slope(c[q] - m[q], p[q] - c[q], lim);
  return r;
}

}  // namespace freeflight::flow
