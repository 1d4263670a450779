#pragma once
// 5x5 blocks of the implicit operator (face Jacobians A+-, inverted diagonal blocks) stored in single
// precision. At 64^3 cells the symmetric Gauss-Seidel sweeps are bound by the memory traffic of these
// blocks (seven per cell update), and storing them as float halves it: bench/flow measured 0.48 -> 0.26
// us per cell per sweep and 1.21 -> 0.85 us per cell per Newton sub-iteration. The arithmetic stays in
// double. The operator is already an approximation (first-order Steger-Warming against the second-order
// residual), so rounding its entries by 6e-8 relative changes the Newton iteration negligibly and its
// fixed point not at all: the residual, and so the converged answer, is computed in double.

#include "core/block5.hpp"

namespace freeflight::flow {

struct Block5f {
  float a[5][5] = {};
};

inline Block5f to_single(const Block5& b) {
  Block5f f;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) f.a[r][c] = static_cast<float>(b.a[r][c]);
  return f;
}

inline Block5 to_double(const Block5f& f) {
  Block5 b;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) b.a[r][c] = static_cast<double>(f.a[r][c]);
  return b;
}

// m x in double.
inline Vec5 mul(const Block5f& m, const Vec5& x) {
  Vec5 r{};
  for (int i = 0; i < 5; ++i) {
    double s = 0.0;
    for (int j = 0; j < 5; ++j) s += static_cast<double>(m.a[i][j]) * x[j];
    r[i] = s;
  }
  return r;
}

}  // namespace freeflight::flow
