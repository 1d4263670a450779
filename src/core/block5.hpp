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

// The inverse by Gauss-Jordan elimination with partial pivoting, in place: column k of the working
// matrix, once it is the pivot column, holds the inverse's column of the pivot row's identity entry, and
// the row interchanges are undone on the columns at the end. This is the elimination on [A | I] without
// the operations on entries of the identity half that are still exact zeros (x - l * 0, 0 * r), so the
// result is the [A | I] elimination's bit for bit, in about half the work. A singular block gives NaN
// entries. The implicit sweeps apply inverted diagonal blocks as matrix-vector products (five independent
// dot products) instead of LU substitutions (a division per row) on the Gauss-Seidel recurrence from cell
// to cell; inverting costs little more than factoring, once per operator build.
inline Block5 inverse(const Block5& a) {
  Block5 m = a;
  int swapped_with[5];
  for (int k = 0; k < 5; ++k) {
    int p = k;
    for (int r = k + 1; r < 5; ++r)
      if (std::abs(m.a[r][k]) > std::abs(m.a[p][k])) p = r;
    if (m.a[p][k] == 0.0) {
      for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 5; ++c) m.a[r][c] = std::numeric_limits<double>::quiet_NaN();
      return m;
    }
    swapped_with[k] = p;
    if (p != k)
      for (int c = 0; c < 5; ++c) std::swap(m.a[k][c], m.a[p][c]);
    const double rp = 1.0 / m.a[k][k];
    m.a[k][k] = 1.0;
    for (int c = 0; c < 5; ++c) m.a[k][c] *= rp;
    for (int r = 0; r < 5; ++r) {
      if (r == k) continue;
      const double l = m.a[r][k];
      m.a[r][k] = 0.0;
      for (int c = 0; c < 5; ++c) m.a[r][c] -= l * m.a[k][c];
    }
  }
  for (int k = 4; k >= 0; --k)
    if (swapped_with[k] != k)
      for (int r = 0; r < 5; ++r) std::swap(m.a[r][k], m.a[r][swapped_with[k]]);
  return m;
}

}  // namespace freeflight
