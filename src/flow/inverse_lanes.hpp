#pragma once
// Inverting the implicit operator's diagonal blocks a SIMD register of cells at a time (issue 12).

#include "core/block5.hpp"
#include "flow/block5f.hpp"
#include "flow/lanes.hpp"

namespace freeflight::flow {

// The inverses of a register's worth of blocks (each the transpose of a diagonal block), rounded into
// their transposes' float blocks: inverse()'s Gauss-Jordan across the lanes, in place and without row
// exchanges, which are inverse()'s operations whenever its partial pivoting keeps every pivot on the diagonal
// (no larger entry below a pivot, no zero pivot; the usual case for V/dt I plus the split Jacobians). A block
// for which that fails is inverted by inverse() itself, so every result is inverse()'s.
inline void invert_lanes(const Block5 (&t)[lane_count<Lanes>()], Block5f* out) {
  constexpr int lanes = lane_count<Lanes>();
  // In place: after step p, column p holds the inverse's column p (inverse()'s right half) where the
  // left half's column would be e_p; the same products and differences, on half the columns.
  Lanes m[5][5];
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) m[r][c] = Lanes([&](auto l) { return t[l].a[r][c]; });
  Lanes::mask_type exchange(false);
  for (int p = 0; p < 5; ++p) {
    const Lanes pivot = abs_of(m[p][p]);
    for (int r = p + 1; r < 5; ++r) exchange = exchange || abs_of(m[r][p]) > pivot;
    exchange = exchange || m[p][p] == 0.0;
    const Lanes rp = 1.0 / m[p][p];
    m[p][p] = 1.0;
    for (int c = 0; c < 5; ++c) m[p][c] *= rp;
    for (int r = 0; r < 5; ++r) {
      if (r == p) continue;
      const Lanes l = m[r][p];
      m[r][p] = 0.0;
      for (int c = 0; c < 5; ++c) m[r][c] -= l * m[p][c];
    }
  }
  for (int l = 0; l < lanes; ++l) {
    if (exchange[l]) {
      out[l] = from_transpose(inverse(t[l]));
      continue;
    }
    for (int c = 0; c < 5; ++c)
      for (int r = 0; r < 5; ++r) out[l].col[c][r] = static_cast<float>(lane_of(m[c][r], l));
  }
}

}  // namespace freeflight::flow
