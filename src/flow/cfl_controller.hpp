#pragma once
// Automatic CFL control of steady runs (as SU2's adaptive CFL): after a step whose global residual fell,
// the CFL grows by a factor up to a ceiling; after a step whose residual rose markedly it is cut; a step
// that left physics (negative density or pressure, not finite) is redone from its saved state with the
// CFL cut, until the CFL would fall below a floor, where the run stops. The decisions depend only on the
// globally reduced residual norms and failure flag, so every rank takes the same ones.

#include <optional>

namespace freeflight::flow {

struct CflSettings {
  bool enabled = true;      // steady runs only; unsteady runs use dt
  double growth = 1.5;      // factor after a step whose residual fell
  double cut = 0.5;         // factor after a failed step (redone) or a marked rise
  double max = 1000.0;      // ceiling of the grown CFL (a deck's CFL schedule replaces it: flow_run.cpp)
  double min = 0.1;         // floor: a failure that would cut below it stops the run
  double rise_limit = 1.5;  // a residual above this multiple of the previous one cuts the CFL
};

// The CFL of the next step after a good step with total residual `residual` that followed one with
// `previous` (previous <= 0: no earlier step, the CFL is kept).
double cfl_after_good_step(const CflSettings& s, double cfl, double residual, double previous);

// The CFL to redo a failed step with, or nothing when it would fall below the floor (the run stops).
std::optional<double> cfl_after_failed_step(const CflSettings& s, double cfl);

}  // namespace freeflight::flow
