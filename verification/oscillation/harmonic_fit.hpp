#pragma once
// In-phase and out-of-phase parts of a periodic response: the least-squares fit
//     y(t) = a0 + a_sin sin(omega t + phase) + a_cos cos(omega t + phase)
// over the samples, solved from its 3 x 3 normal equations. With the forcing alpha = A sin(omega t + phase),
// a_sin / A is the in-phase derivative and a_cos / (A omega) the out-of-phase (rate) derivative.

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace freeflight::verification {

struct HarmonicFit {
  double mean = 0.0, in_phase = 0.0, out_of_phase = 0.0;
  double rms_residual = 0.0;  // of the fit over the samples
};

inline HarmonicFit fit_harmonic(const std::vector<double>& t, const std::vector<double>& y, double omega,
                                double phase) {
  if (t.size() != y.size() || t.size() < 3) throw std::invalid_argument("fit_harmonic: too few samples");
  std::array<std::array<double, 4>, 3> m{};  // augmented normal equations
  for (std::size_t n = 0; n < t.size(); ++n) {
    const double b[3] = {1.0, std::sin(omega * t[n] + phase), std::cos(omega * t[n] + phase)};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] += b[r] * b[c];
      m[r][3] += b[r] * y[n];
    }
  }
  for (int p = 0; p < 3; ++p)  // Gauss-Jordan; the matrix is symmetric positive definite
    for (int r = 0; r < 3; ++r) {
      if (r == p) continue;
      const double f = m[r][p] / m[p][p];
      for (int c = p; c < 4; ++c) m[r][c] -= f * m[p][c];
    }
  HarmonicFit f{m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2], 0.0};
  double s = 0.0;
  for (std::size_t n = 0; n < t.size(); ++n) {
    const double e = y[n] - f.mean - f.in_phase * std::sin(omega * t[n] + phase) -
                     f.out_of_phase * std::cos(omega * t[n] + phase);
    s += e * e;
  }
  f.rms_residual = std::sqrt(s / double(t.size()));
  return f;
}

}  // namespace freeflight::verification
