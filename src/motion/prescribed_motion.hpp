#pragma once
// Prescribed hinge motion of a store moving component (thesis Appendix B.4, Beggar's "store moving
// component with prescribed motion"): a trapezoidal profile of hinge rate. The rate is 0 until
// `motion_begins`, rises linearly to `max_rate` at `acceleration_ends`, holds it until
// `deceleration_begins`, falls linearly to 0 at `motion_ends`. Any number of further cycles ("additional
// prescribed motion cycle") follow, each adding its own trapezoid; the angle accumulates.

#include <vector>

namespace freeflight::motion {

struct MotionCycle {
  double motion_begins = 0.0;        // s
  double acceleration_ends = 0.0;    // s
  double deceleration_begins = 0.0;  // s
  double motion_ends = 0.0;          // s
  double max_rate = 0.0;             // rad/s (signed)
};

struct HingeKinematics {
  double angle = 0.0;         // rad, relative to the initial angle
  double rate = 0.0;          // rad/s
  double acceleration = 0.0;  // rad/s^2
};

// A cycle is valid when begins < acceleration_ends <= deceleration_begins < ends (finite accelerations).
bool is_valid(const MotionCycle& c);

// Angle, rate and acceleration of one cycle at time t; the angle is the exact integral of the rate.
// `phase_time` picks the phase (piece of the piecewise-quadratic angle) whose formula is evaluated at t: an
// integrator step that ends on a corner must see the phase it integrated through, not the next one, or RK4
// loses its order there. By default the phase is the one containing t.
HingeKinematics cycle_kinematics(const MotionCycle& c, double t, double phase_time);
inline HingeKinematics cycle_kinematics(const MotionCycle& c, double t) { return cycle_kinematics(c, t, t); }

// The sum over cycles. Acceleration is discontinuous at the four corners of each cycle; the integrator
// splits its steps there (`breakpoints`).
HingeKinematics prescribed_kinematics(const std::vector<MotionCycle>& cycles, double t, double phase_time);
inline HingeKinematics prescribed_kinematics(const std::vector<MotionCycle>& cycles, double t) {
  return prescribed_kinematics(cycles, t, t);
}
void append_breakpoints(const std::vector<MotionCycle>& cycles, std::vector<double>& out);

}  // namespace freeflight::motion
