#pragma once
// Turns a sequence of wrapped angles (each in (-pi, pi]) into a continuous, cumulative one, so that a
// store rolling through two turns reports 720 deg, not 0 (DESIGN.md "G&C telemetry frame").

#include <cmath>
#include <numbers>

namespace freeflight {

class AngleUnwrapper {
 public:
  // Feed the next wrapped sample; returns the unwrapped angle. Assumes successive samples differ by less
  // than pi, which holds when the sampling resolves the rotation.
  double operator()(double wrapped) {
    if (!m_started) {
      m_started = true;
      m_last = wrapped;
      return wrapped;
    }
    constexpr double two_pi = 2.0 * std::numbers::pi;
    const double delta = std::remainder(wrapped - m_last, two_pi);
    m_last += delta;
    return m_last;
  }
  double value() const { return m_last; }
  void reset(double unwrapped) {
    m_started = true;
    m_last = unwrapped;
  }

 private:
  bool m_started = false;
  double m_last = 0.0;
};

}  // namespace freeflight
