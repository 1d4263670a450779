#pragma once
// Runtime choices of the flow numerics (STYLE.md "One place for runtime choice"): enums chosen once at the
// top and dispatched by a switch outside the hot loops, with plain parameter structs.

#include <limits>
#include "core/enum_names.hpp"

namespace freeflight::flow {

enum class Scheme { roe, steger_warming };
enum class Limiter { first_order, minmod, van_albada };
inline constexpr EnumName<Scheme> scheme_names[] = {{Scheme::roe, "roe"},
                                                    {Scheme::steger_warming, "steger_warming"}};
constexpr std::span<const EnumName<Scheme>> enum_names(Scheme) { return scheme_names; }
inline constexpr EnumName<Limiter> limiter_names[] = {
    {Limiter::van_albada, "van_albada"}, {Limiter::minmod, "minmod"}, {Limiter::first_order, "first_order"}};
constexpr std::span<const EnumName<Limiter>> enum_names(Limiter) { return limiter_names; }

struct FluxParams {
  // The run's ratio of specific heats: coupling::run_flow sets it from the free stream (the deck's
  // [freestream] gamma), the one source of gamma for a run. NaN until set, so that a forgotten gamma
  // cannot pass for 1.4 (advance_step refuses a gamma that differs from the free stream's).
  double gamma = std::numeric_limits<double>::quiet_NaN();
  // Harten's entropy fix for Roe: eigenvalues below delta = entropy_fix * a are replaced by
  // (lambda^2 + delta^2) / (2 delta). Relative to the Roe-averaged sound speed, so it is frame-invariant.
  double entropy_fix = 0.1;
  // Einfeldt's positivity fallback for Roe (flow/roe.hpp): HLLE's flux at a face whose linearised Riemann
  // problem has an intermediate density or pressure that is not positive.
  bool positivity_fallback = true;
};

}  // namespace freeflight::flow
