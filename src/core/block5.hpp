#pragma once
// Fixed-size 5-vectors and 5x5 blocks for the conserved variables (rho, rho u, rho v, rho w, E) and
// their flux Jacobians. Values on the stack, no allocation: these sit in the hot loops of the implicit
// operator (DESIGN.md "Performance principles").

#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace freeflight {

using Vec5 = std::array<double, 5>;

struct Block5 {
  double a[5][5] = {};

  static constexpr Block5 identity() {
    Block5 b;
    for (int i = 0; i < 5; ++i) b.a[i][i] = 1.0;
    return b;
  }
  constexpr double& operator()(int r, int c) { return a[r][c]; }
  constexpr double operator()(int r, int c) const { return a[r][c]; }
};

constexpr Vec5 operator+(const Vec5& x, const Vec5& y) {
  Vec5 r{};
  for (int i = 0; i < 5; ++i) r[i] = x[i] + y[i];
  return r;
}
constexpr Vec5 operator-(const Vec5& x, const Vec5& y) {
  Vec5 r{};
  for (int i = 0; i < 5; ++i) r[i] = x[i] - y[i];
  return r;
}
constexpr Vec5 operator*(double s, const Vec5& x) {
  Vec5 r{};
  for (int i = 0; i < 5; ++i) r[i] = s * x[i];
  return r;
}

constexpr Block5 transpose(const Block5& x) {
  Block5 t;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) t.a[j][i] = x.a[i][j];
  return t;
}

constexpr Block5 operator+(const Block5& x, const Block5& y) {
  Block5 r;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) r.a[i][j] = x.a[i][j] + y.a[i][j];
  return r;
}
constexpr Block5 operator-(const Block5& x, const Block5& y) {
  Block5 r;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) r.a[i][j] = x.a[i][j] - y.a[i][j];
  return r;
}
constexpr Block5 operator*(double s, const Block5& x) {
  Block5 r;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) r.a[i][j] = s * x.a[i][j];
  return r;
}
constexpr Block5 operator*(const Block5& x, const Block5& y) {
  Block5 r;
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 5; ++k) {
      const double xik = x.a[i][k];
      for (int j = 0; j < 5; ++j) r.a[i][j] += xik * y.a[k][j];
    }
  return r;
}
constexpr Vec5 operator*(const Block5& m, const Vec5& v) {
  Vec5 r{};
  for (int i = 0; i < 5; ++i)
    r[i] = m.a[i][0] * v[0] + m.a[i][1] * v[1] + m.a[i][2] * v[2] + m.a[i][3] * v[3] + m.a[i][4] * v[4];
  return r;
}

// LU factors of a 5x5 block with partial pivoting, P A = L U; L has a unit diagonal and both are stored
// in `lu`. Factor once per cell and sweep, solve many times.
struct Block5Lu {
  Block5 lu;
  int pivot[5] = {0, 1, 2, 3, 4};
  bool singular = false;
};

constexpr Block5Lu lu_factor(const Block5& a) {
  Block5Lu f{a, {0, 1, 2, 3, 4}, false};
  Block5& m = f.lu;
  for (int k = 0; k < 5; ++k) {
    int p = k;
    double best = m.a[k][k] < 0 ? -m.a[k][k] : m.a[k][k];
    for (int r = k + 1; r < 5; ++r) {
      const double v = m.a[r][k] < 0 ? -m.a[r][k] : m.a[r][k];
      if (v > best) {
        best = v;
        p = r;
      }
    }
    if (best == 0.0) {
      f.singular = true;
      return f;
    }
    if (p != k) {
      for (int c = 0; c < 5; ++c) {
        const double t = m.a[k][c];
        m.a[k][c] = m.a[p][c];
        m.a[p][c] = t;
      }
      const int t = f.pivot[k];
      f.pivot[k] = f.pivot[p];
      f.pivot[p] = t;
    }
    const double inv = 1.0 / m.a[k][k];
    for (int r = k + 1; r < 5; ++r) {
      const double l = m.a[r][k] * inv;
      m.a[r][k] = l;
      for (int c = k + 1; c < 5; ++c) m.a[r][c] -= l * m.a[k][c];
    }
  }
  return f;
}

// Solves A x = b from the factors of A.
constexpr Vec5 lu_solve(const Block5Lu& f, const Vec5& b) {
  Vec5 x{};
  for (int i = 0; i < 5; ++i) {
    double s = b[f.pivot[i]];
    for (int j = 0; j < i; ++j) s -= f.lu.a[i][j] * x[j];
    x[i] = s;
  }
  for (int i = 4; i >= 0; --i) {
    double s = x[i];
    for (int j = i + 1; j < 5; ++j) s -= f.lu.a[i][j] * x[j];
    x[i] = s / f.lu.a[i][i];
  }
  return x;
}

// The inverse by Gauss-Jordan elimination with partial pivoting on [A | I]; a singular block gives NaN
// entries. The implicit sweeps apply inverted diagonal blocks as matrix-vector products (five independent
// dot products, ~8 ns) instead of LU substitutions (~70 ns, a division per row) on the Gauss-Seidel
// recurrence from cell to cell; inverting costs ~35 ns more than factoring, once per sub-iteration.
inline Block5 inverse(const Block5& a) {
  double m[5][10];
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) {
      m[r][c] = a.a[r][c];
      m[r][5 + c] = r == c ? 1.0 : 0.0;
    }
  Block5 inv;
  for (int k = 0; k < 5; ++k) {
    int p = k;
    for (int r = k + 1; r < 5; ++r)
      if (std::abs(m[r][k]) > std::abs(m[p][k])) p = r;
    if (m[p][k] == 0.0) {
      for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 5; ++c) inv.a[r][c] = std::numeric_limits<double>::quiet_NaN();
      return inv;
    }
    if (p != k)
      for (int c = 0; c < 10; ++c) std::swap(m[k][c], m[p][c]);
    const double rp = 1.0 / m[k][k];
    for (int c = 0; c < 10; ++c) m[k][c] *= rp;
    for (int r = 0; r < 5; ++r) {
      if (r == k) continue;
      const double l = m[r][k];
      for (int c = 0; c < 10; ++c) m[r][c] -= l * m[k][c];
    }
  }
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) inv.a[r][c] = m[r][5 + c];
  return inv;
}

}  // namespace freeflight
