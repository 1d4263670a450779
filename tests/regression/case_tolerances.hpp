#pragma once
// The tolerances of each regression case, in one table that the ctest comparisons (regression_compare
// --case NAME) and the perturbation tests (test_field_compare.cpp) share. Each is justified by what was
// measured when the references were made (tests/regression/README.md, "Tolerances"):
//  - a round-off or solver change must pass: the same case run with the red-black smoother instead of
//    the lexicographic sweep, another iteration to the same discrete answer. A vectorised kernel or a
//    reordered sum changes the residual by round-off, an operator stored in single precision (or reused
//    Jacobians) changes the iteration but not the equations it converges to: each moves the answer by
//    the iteration's remaining error, which is what the other smoother measures;
//  - a physics change must fail: the same case with the minmod limiter instead of van Albada (or, for
//    the free stream, any loss of the geometric conservation law).
// Errors below are max |run - reference| / scale of the variable (field_compare.hpp), the largest over
// the five variables.

#include <optional>
#include <span>
#include <string_view>

#include "field_compare.hpp"

namespace freeflight::regression {

struct CaseTolerance {
  std::string_view name;
  Tolerance field;
  // Steady cases (they stop at a residual drop): the final l2_norm of residuals.csv within this factor
  // of the reference's, and the step count within this fraction of it; 0: not checked.
  double residual_factor = 0.0;
  double steps_fraction = 0.0;
};

// Measured by tests/regression/measure-margins on the stored references (numbers: the largest
// difference over the five variables, as a fraction of the variable's scale).
//
// Steady cases converge 8 orders. The red-black smoother ends 2.2e-9 (ramp) and 6.9e-8 (cylinder: Mach
// 0.3, whose slowest modes are the least converged) from the stored answer; minmod 2.1e-2 and 3.0e-2.
// Ramp 1e-6 and cylinder 1e-5 pass the first with margins of 460 and 140 and fail the second by 2e4
// and 3e3. The residual: both stop at the 8-order target, so their final l2_norm differs by a few per
// cent (1.02 to 1.08 measured); a factor 10 catches a run that ended at its step limit instead. Steps:
// red-black takes 198 against 197 (ramp) and 597 against 594 (cylinder), minmod 146 and 647; Jacobian
// reuse or a single-precision operator may change the count without changing the answer, so only a run
// that takes half again or half as many steps (a convergence breakdown) fails.
inline constexpr Tolerance ramp_field{1e-6, 1e-6};
inline constexpr Tolerance cylinder_field{1e-5, 1e-5};
inline constexpr double steady_residual_factor = 10.0;
inline constexpr double steady_steps_fraction = 0.5;

// Unsteady cases run 6 Newton sub-iterations of 6 sweeps (converged far below the time error). The
// red-black smoother changes the answer by 1.4e-7 (overset) and 4.1e-7 (vortex), minmod by 4.0e-2 and
// 2.5e-2, the examples' 3 x 4 sub-iterations (overset) by 3.3e-3. 1e-5 passes the first with margins of
// 70 and 24 and fails the others by 330 to 4,000.
inline constexpr Tolerance unsteady_field{1e-5, 1e-5};

// The free stream is exact: on the moving wavy grid the field stays uniform to round-off (1.5e-15 of a
// variable's scale between two smoothers or limiters; verification/freestream bounds the deviation from
// the free stream by 1e-12). The same bound here: rtol 0 (the free stream's value is the scale), atol
// 1e-12, a margin of 700; a perturbation of 1e-10 fails (test_field_compare.cpp).
inline constexpr Tolerance freestream_field{0.0, 1e-12};

inline constexpr CaseTolerance case_tolerances[] = {
    {"ramp", ramp_field, steady_residual_factor, steady_steps_fraction},
    {"cylinder", cylinder_field, steady_residual_factor, steady_steps_fraction},
    {"freestream", freestream_field, 0.0, 0.0},
    {"overset", unsteady_field, 0.0, 0.0},
    {"vortex", unsteady_field, 0.0, 0.0},
};

inline std::optional<CaseTolerance> case_tolerance(std::string_view name) {
  for (const CaseTolerance& c : case_tolerances)
    if (c.name == name) return c;
  return std::nullopt;
}

}  // namespace freeflight::regression
