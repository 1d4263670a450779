#include "motion/prescribed_motion.hpp"

namespace freeflight::motion {

bool is_valid(const MotionCycle& c) {
  return c.motion_begins < c.acceleration_ends && c.acceleration_ends <= c.deceleration_begins &&
         c.deceleration_begins < c.motion_ends;
}

HingeKinematics cycle_kinematics(const MotionCycle& c, double t, double phase_time) {
  const double t0 = c.motion_begins, t1 = c.acceleration_ends, t2 = c.deceleration_begins, t3 = c.motion_ends;
  const double w = c.max_rate;
  const double a_up = w / (t1 - t0), a_down = w / (t3 - t2);
  // Angle swept by each phase, so that later phases start from the exact accumulated angle.
  const double ramp_up = 0.5 * w * (t1 - t0);
  const double hold = w * (t2 - t1);
  HingeKinematics k;
  const double p = phase_time;
  if (p <= t0) return k;
  if (p < t1) {
    const double s = t - t0;
    k.acceleration = a_up;
    k.rate = a_up * s;
    k.angle = 0.5 * a_up * s * s;
  } else if (p < t2) {
    k.rate = w;
    k.angle = ramp_up + w * (t - t1);
  } else if (p < t3) {
    const double s = t - t2;
    k.acceleration = -a_down;
    k.rate = w - a_down * s;
    k.angle = ramp_up + hold + w * s - 0.5 * a_down * s * s;
  } else {
    k.angle = ramp_up + hold + 0.5 * w * (t3 - t2);
  }
  return k;
}

HingeKinematics prescribed_kinematics(const std::vector<MotionCycle>& cycles, double t, double phase_time) {
  HingeKinematics sum;
  for (const MotionCycle& c : cycles) {
    const HingeKinematics k = cycle_kinematics(c, t, phase_time);
    sum.angle += k.angle;
    sum.rate += k.rate;
    sum.acceleration += k.acceleration;
  }
  return sum;
}

void append_breakpoints(const std::vector<MotionCycle>& cycles, std::vector<double>& out) {
  for (const MotionCycle& c : cycles) {
    out.push_back(c.motion_begins);
    out.push_back(c.acceleration_ends);
    out.push_back(c.deceleration_begins);
    out.push_back(c.motion_ends);
  }
}

}  // namespace freeflight::motion
