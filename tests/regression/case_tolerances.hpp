#pragma once
// The tolerances of each regression case, in one table that the ctest comparisons (regression_compare
// --case NAME) and the perturbation tests (test_field_compare.cpp) share. Each is justified by what was
// measured when the references were made (tests/regression/README.md, "Tolerances"):
//  - a round-off or solver change must pass: the same case run with the red-black smoother instead of
//    the lexicographic sweep (another iteration to the same discrete answer; a vectorised kernel, a
//    reordered sum or an operator stored in single precision changes the answer less than that);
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

// Steady cases converge 8 orders: the red-black smoother then ends within 3.6e-9 (ramp) and 5e-8
// (cylinder) of the lexicographic answer, minmod 1.2e-2 to 4.3e-2 away. 1e-6 passes the first with a
// margin of 20 (cylinder) and fails the second by 10^4. The residual: both stop at the 8-order target,
// so the final l2_norm differs by a few per cent (1.02 to 1.08 measured); a factor 10 catches a run that
// ended at its step limit instead. Steps: red-black needs 197 / 198 and 317 / 317, minmod 146 and 380;
// Jacobian reuse or a single-precision operator may change the count without changing the answer, so
// only a run that takes half again or half as many steps (a convergence breakdown) fails.
inline constexpr Tolerance steady_field{1e-6, 1e-6};
inline constexpr double steady_residual_factor = 10.0;
inline constexpr double steady_steps_fraction = 0.5;

// Unsteady cases run 6 Newton sub-iterations of 6 sweeps (converged far below the time error): the
// red-black smoother changes the answer by 1.4e-7 (overset) and 4.5e-7 (vortex), minmod by 1.1e-2 to
// 4e-2, and 4 x 4 or 3 x 4 sub-iterations instead of 6 x 6 (a change of the iteration, which a deck
// change is) by 3.4e-3 (overset) and 7.7e-4 (vortex). 1e-5 passes the first with a margin of 20 and
// fails the others by 77 to 4,000.
inline constexpr Tolerance unsteady_field{1e-5, 1e-5};

// The free stream is exact: on the moving wavy grid the field stays uniform to round-off (7.6e-15 of
// a variable's scale between two smoothers; verification/freestream bounds the deviation from the free
// stream by 1e-12). The same bound here: rtol 0 (the free stream's value is the scale), atol 1e-12.
inline constexpr Tolerance freestream_field{0.0, 1e-12};

inline constexpr CaseTolerance case_tolerances[] = {
    {"ramp", steady_field, steady_residual_factor, steady_steps_fraction},
    {"cylinder", steady_field, steady_residual_factor, steady_steps_fraction},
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
