// Forced pitch oscillation (issue 8, verification): a flat plate at Mach 2 pitches about its leading edge
// by 0.5 deg sin(omega t) (examples/forced-oscillation/flat_plate.toml). The moment about the pitch axis,
// fitted over whole periods after the first by C = c0 + a sin(omega t) + b cos(omega t), gives the
// in-phase derivative C_m_alpha = a / A and the out-of-phase one C_m_q + C_m_alpha_dot =
// b / (A omega c / U), compared with linearised supersonic theory at low frequency (flat_plate_theory.hpp:
// -2 / beta = -1.1547 and -(4/3)(M^2 - 2) / beta^3 = -0.5132 at M = 2).
//
// Tolerances. The theory is exact for the inviscid plate in the limits of small amplitude (0.5 deg: the
// moment is odd in the angle, so the first nonlinear term is cubic, ~1e-4 relative), low frequency (terms
// of relative order (omega c / U)^2 = 0.04 times coefficients that the runs show to be small: halving the
// frequency moves the damping by 0.3 %) and fine grids (the example's 40 cells on the plate and twice as
// many agree to 0.1 % in C_m_alpha and 0.1 % in the damping). Measured: C_m_alpha within 0.2 %, the damping
// within 0.4 %. The bounds, 1 % and 2 %, leave room for those errors and still fail for an error of the
// kind that matters: a step whose implicit system is not converged lags, and 3 Newton sub-iterations of
// 6 sweeps instead of 12 of 16 put the damping 14 % off; a one-sided time level or a wrong grid speed in
// the moving far field or wall does more. First-order piston theory (M -> infinity) gives -1 and -0.667
// here: the Euler runs must be closer to the linear theory than to it, and they are, by two orders.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "case/case.hpp"
#include "coupling/flow_run.hpp"
#include "flat_plate_theory.hpp"
#include "harmonic_fit.hpp"

namespace freeflight {
namespace {

namespace fs = std::filesystem;
using verification::fit_harmonic;
using verification::flat_plate_linear_theory;
using verification::flat_plate_piston_theory;
using verification::PitchDerivatives;

struct Measured {
  PitchDerivatives d;
  double rms = 0.0;  // of the harmonic fit, relative to the response's amplitude
};

// Runs `deck` and fits the moment about the oscillation axis of its one body.
Measured run_oscillation(const fs::path& deck) {
  const deck::Case c = deck::load_case(deck);
  EXPECT_TRUE(c.flow);
  const coupling::FlowConfig& cfg = *c.flow;
  const auto& osc = std::get<motion::OscillationMotion>(cfg.bodies.at(0).motion);
  coupling::RunContext ctx;
  ctx.output_dir = fs::temp_directory_path() / ("ff_verify_oscillation_" + c.name);
  fs::remove_all(ctx.output_dir);
  fs::create_directories(ctx.output_dir);
  ctx.quiet = true;
  const coupling::FlowResult r = coupling::run_flow(cfg, ctx);

  const double mach = cfg.freestream.mach;  // the plate's reference point (the pivot) is at rest
  const double q = 0.5 * mach * mach;
  const double area = cfg.bodies[0].reference_area, length = cfg.bodies[0].reference_length;
  const double period = 2.0 * std::numbers::pi / osc.frequency;
  std::vector<double> t, cm;
  for (std::size_t s = 0; s < r.load_times.size(); ++s) {
    if (r.load_times[s] <= period * (1.0 + 1e-9)) continue;  // the first period: the start-up
    t.push_back(r.load_times[s]);
    cm.push_back(dot(r.body_loads[s][0].moment, osc.axis) / (q * area * length));
  }
  const verification::HarmonicFit f = fit_harmonic(t, cm, osc.frequency, osc.phase);
  Measured m;
  m.d.cm_alpha = f.in_phase / osc.amplitude;
  m.d.cm_damping = f.out_of_phase / (osc.amplitude * osc.frequency * length / mach);
  m.rms = f.rms_residual / std::hypot(f.in_phase, f.out_of_phase);
  return m;
}

void report(const std::string& what, const Measured& m, const PitchDerivatives& theory) {
  const PitchDerivatives piston = flat_plate_piston_theory(2.0, 0.0);
  std::printf(
      "%s: C_m_alpha %.5f (theory %.5f, %+.2f %%; piston %.3f), C_m_q + C_m_alpha_dot %.5f (theory %.5f, "
      "%+.2f %%; piston %.3f), fit rms %.1e of the amplitude\n",
      what.c_str(), m.d.cm_alpha, theory.cm_alpha, 100.0 * (m.d.cm_alpha / theory.cm_alpha - 1.0),
      piston.cm_alpha, m.d.cm_damping, theory.cm_damping, 100.0 * (m.d.cm_damping / theory.cm_damping - 1.0),
      piston.cm_damping, m.rms);
  std::ofstream md("report_oscillation_" + what + ".md");
  md << "## Forced pitch oscillation, flat plate at Mach 2: " << what << "\n\n"
     << "C_m_alpha " << m.d.cm_alpha << " (linear theory " << theory.cm_alpha << "), C_m_q + C_m_alpha_dot "
     << m.d.cm_damping << " (theory " << theory.cm_damping << ").\n";
}

void expect_theory(const Measured& m, const PitchDerivatives& theory) {
  EXPECT_NEAR(m.d.cm_alpha, theory.cm_alpha, 0.01 * std::abs(theory.cm_alpha));
  EXPECT_NEAR(m.d.cm_damping, theory.cm_damping, 0.02 * std::abs(theory.cm_damping));
  EXPECT_LT(m.rms, 1e-3);  // the response is the forcing's harmonic: the fit leaves nothing behind
}

const fs::path source = FREEFLIGHT_SOURCE_DIR;

TEST(HarmonicFit, RecoversInPhaseAndOutOfPhaseParts) {
  std::vector<double> t, y;
  for (int n = 0; n < 160; ++n) {
    t.push_back(0.1 * n + 3.0);
    y.push_back(0.2 - 1.5 * std::sin(0.7 * t.back() + 0.3) + 0.04 * std::cos(0.7 * t.back() + 0.3));
  }
  const verification::HarmonicFit f = fit_harmonic(t, y, 0.7, 0.3);
  EXPECT_NEAR(f.mean, 0.2, 1e-12);
  EXPECT_NEAR(f.in_phase, -1.5, 1e-12);
  EXPECT_NEAR(f.out_of_phase, 0.04, 1e-12);
}

TEST(FlatPlatePitch, LinearTheoryLimits) {
  // At the leading edge the damping is -(4/3)(M^2 - 2) / beta^3: zero at M = sqrt 2; at mid-chord the
  // static derivative vanishes; at large M both tend to piston theory.
  EXPECT_NEAR(flat_plate_linear_theory(std::sqrt(2.0), 0.0).cm_damping, 0.0, 1e-14);
  EXPECT_NEAR(flat_plate_linear_theory(2.0, 0.5).cm_alpha, 0.0, 1e-15);
  const PitchDerivatives a = flat_plate_linear_theory(100.0, 0.25), b = flat_plate_piston_theory(100.0, 0.25);
  EXPECT_NEAR(a.cm_alpha / b.cm_alpha, 1.0, 1e-4);
  EXPECT_NEAR(a.cm_damping / b.cm_damping, 1.0, 1e-3);
}

TEST(FlatPlatePitch, ExampleDeck) {
  const Measured m = run_oscillation(source / "examples/forced-oscillation/flat_plate.toml");
  const PitchDerivatives theory = flat_plate_linear_theory(2.0, 0.0);
  report("example", m, theory);
  expect_theory(m, theory);
}

TEST(FlatPlatePitch, FinerGrid) {
  const Measured m = run_oscillation(source / "verification/oscillation/flat_plate_fine.toml");
  const PitchDerivatives theory = flat_plate_linear_theory(2.0, 0.0);
  report("fine", m, theory);
  expect_theory(m, theory);
}

TEST(FlatPlatePitch, LowerFrequency) {
  const Measured m = run_oscillation(source / "verification/oscillation/flat_plate_low_frequency.toml");
  const PitchDerivatives theory = flat_plate_linear_theory(2.0, 0.0);
  report("low_frequency", m, theory);
  expect_theory(m, theory);
}

}  // namespace
}  // namespace freeflight
