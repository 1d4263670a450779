#pragma once
// A store moving component (SMC, thesis §2.3.3): a rigid body joined to its store's main body by a hinge
// with one rotational degree of freedom about an axis through a point, both fixed in the main body. Its
// hinge motion is either prescribed (motion/prescribed_motion.hpp) or free, driven by its loads with an
// optional torsional spring, damper and angle stops.

#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "core/rigid_transform.hpp"
#include "motion/mass_properties.hpp"
#include "motion/prescribed_motion.hpp"

namespace freeflight::motion {

enum class HingeMode { prescribed, free };
inline constexpr EnumName<HingeMode> hinge_mode_names[] = {{HingeMode::prescribed, "prescribed"},
                                                           {HingeMode::free, "free"}};
constexpr std::span<const EnumName<HingeMode>> enum_names(HingeMode) { return hinge_mode_names; }

// The hinge law of a free component: Q = -k (angle - rest) - c rate, plus, outside [min, max], a stiff
// penalty spring and damper. A penalty stop is an internal force pair, so it keeps the system's momentum
// (an impulsive clamp would not unless solved with the full mass matrix); its stiffness must be resolved by
// the time step (period 2 pi sqrt(I_hinge / k_stop) >> dt).
struct FreeHinge {
  double spring_stiffness = 0.0;   // N m / rad
  double spring_rest_angle = 0.0;  // rad, absolute hinge angle at which the spring is slack
  double damping = 0.0;            // N m s / rad
  bool has_stops = false;
  double min_angle = 0.0;       // rad
  double max_angle = 0.0;       // rad
  double stop_stiffness = 0.0;  // N m / rad
  double stop_damping = 0.0;    // N m s / rad
};

struct HingedComponent {
  std::string name;
  MassProperties mass;       // inertia about the component's own CG, in its own axes
  Vec3 cg;                   // the component's CG in its own frame, m
  RigidTransform mount;      // own frame -> main-body frame at zero hinge angle (identity: grids share axes)
  Vec3 hinge_point;          // a point on the hinge axis, main-body frame, m
  Vec3 hinge_axis{0, 0, 1};  // unit, main-body axes (right-hand positive angle)
  double initial_angle = 0.0;  // rad
  HingeMode mode = HingeMode::prescribed;
  std::vector<MotionCycle> cycles;  // prescribed motion: the first cycle and any additional ones
  FreeHinge free;
};

// The hinge rotation: rotation by `angle` about the hinge axis through the hinge point (main-body frame).
RigidTransform hinge_transform(const HingedComponent& c, double angle);
// The component's own frame -> main-body frame at hinge angle `angle` (thesis eq. 36: the store's pose times
// this gives the component's pose, so the store's translation enters once).
RigidTransform component_to_main(const HingedComponent& c, double angle);
// The hinge moment of a free component's spring, damper and stops.
double free_hinge_moment(const FreeHinge& h, double angle, double rate);

}  // namespace freeflight::motion
