#pragma once
// 5x5 blocks of the implicit operator (face Jacobians A+-, inverted diagonal blocks) stored in single
// precision. At 64^3 cells the symmetric Gauss-Seidel sweeps are bound by the memory traffic of these
// blocks (seven per cell update), and storing them as float halves it: bench/flow measured 0.48 -> 0.26
// us per cell per sweep and 1.21 -> 0.85 us per cell per Newton sub-iteration. The arithmetic stays in
// double. The operator is already an approximation (first-order Steger-Warming against the second-order
// residual), so rounding its entries by 6e-8 relative changes the Newton iteration negligibly and its
// fixed point not at all: the residual, and so the converged answer, is computed in double.
//
// Column-major: col[c] is column c, rows 0-4 contiguous. A product M x is then five column updates
// y += col[c] x_c, each a packed float-to-double widening of rows 0-3 and a packed multiply-add (the
// sweeps' hot operation, seven per cell update), where a row-major block needs 25 scalar conversions,
// multiplies and adds. Rows sum in the same order (c = 0..4) as a row-major dot product, so the
// product is the same to the bit when the compiler does not contract a multiply and add into an FMA.

#include <cstring>

#include "core/block5.hpp"

namespace freeflight::flow {

struct Block5f {
  float col[5][5] = {};  // col[c][r] = entry (r, c)
};

inline Block5f to_single(const Block5& b) {
  Block5f f;
  for (int c = 0; c < 5; ++c)
    for (int r = 0; r < 5; ++r) f.col[c][r] = static_cast<float>(b.a[r][c]);
  return f;
}

inline Block5 to_double(const Block5f& f) {
  Block5 b;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) b.a[r][c] = static_cast<double>(f.col[c][r]);
  return b;
}

// The transpose in double, a plain widening of the column-major storage (contiguous, vectorised): row c
// of the result is column c of the block. Kernels that sum or invert blocks work on transposes, since
// (A + B)^T = A^T + B^T and (A^-1)^T = (A^T)^-1.
inline Block5 transpose_to_double(const Block5f& f) {
  Block5 t;
  for (int c = 0; c < 5; ++c)
    for (int r = 0; r < 5; ++r) t.a[c][r] = static_cast<double>(f.col[c][r]);
  return t;
}
// The block whose transpose is t (the inverse of transpose_to_double, rounded to single precision).
inline Block5f from_transpose(const Block5& t) {
  Block5f f;
  for (int c = 0; c < 5; ++c)
    for (int r = 0; r < 5; ++r) f.col[c][r] = static_cast<float>(t.a[c][r]);
  return f;
}

// Four doubles as one value (GCC / Clang vector extension): one AVX register, two SSE2 ones.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // never passed across a call boundary: always inlined
using Double4 = double __attribute__((vector_size(32)));
using Float4 = float __attribute__((vector_size(16)));

// m x in double.
inline Vec5 mul(const Block5f& m, const Vec5& x) {
  Double4 y = {0.0, 0.0, 0.0, 0.0};
  double y4 = 0.0;
  for (int c = 0; c < 5; ++c) {
    Float4 top;
    std::memcpy(&top, m.col[c], sizeof top);
    y += __builtin_convertvector(top, Double4) * x[c];
    y4 += static_cast<double>(m.col[c][4]) * x[c];
  }
  return {y[0], y[1], y[2], y[3], y4};
}
#pragma GCC diagnostic pop

}  // namespace freeflight::flow
