#pragma once
// The reference scales of a flow case (DESIGN.md "Units"): flow/ works with rho* = rho / rho_inf,
// u* = u / a_inf, p* = p / (rho_inf a_inf^2), x* = x / L_ref, t* = t a_inf / L_ref. A non-dimensional deck
// has every scale 1 (its numbers are already non-dimensional and come out as they went in); a
// dimensional deck (Mach + altitude, or Mach + pressure + temperature, and a reference length) has the
// SI values, so that loads come out in N and N m and times in s. One object, filled once in case/.

namespace freeflight {

struct ReferenceScales {
  bool dimensional = false;     // false: every scale is 1 and results stay non-dimensional
  double length = 1.0;          // L_ref, m
  double density = 1.0;         // rho_inf, kg/m^3
  double speed_of_sound = 1.0;  // a_inf, m/s
  double temperature = 1.0;     // T_inf, K (informative; the flow needs none)

  constexpr double velocity() const { return speed_of_sound; }
  constexpr double time() const { return length / speed_of_sound; }
  // The unit of p* (rho_inf a_inf^2); the free-stream static pressure is p_inf = pressure() / gamma.
  constexpr double pressure() const { return density * speed_of_sound * speed_of_sound; }
  constexpr double force() const { return pressure() * length * length; }
  constexpr double moment() const { return force() * length; }
  constexpr double area() const { return length * length; }
};

}  // namespace freeflight
