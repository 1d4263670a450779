#pragma once
// A store: a main body with any number of hinged components, integrated as one multibody system
// (thesis eq. 37-42, formulated here with Kane's equations so that the constraint forces never have to be
// guessed). Unknowns at every Runge-Kutta stage: the main body's CG acceleration and angular acceleration
// and the hinge accelerations of the free components; prescribed components contribute known
// accelerations. The (6 + free) symmetric positive definite mass matrix is factored by Cholesky. With no
// external loads the equations are exactly those of a closed system, so total momentum and angular momentum
// about the system CG are invariants of the ODE, whatever the fins do (tests/motion/test_multibody.cpp).
//
// RK4 over a step (thesis eq. 51-52) with loads supplied per stage by a callable (frozen loads are a
// callable that returns the same loads), gravity re-evaluated per stage; steps are split at the corners of
// the prescribed profiles, where the hinge acceleration jumps, so RK4 keeps its order.

#include <string>
#include <vector>

#include "motion/gravity_field.hpp"
#include "motion/hinged_component.hpp"
#include "motion/rigid_body.hpp"

namespace freeflight::motion {

struct MultibodyDefinition {
  std::string name;
  MassProperties main;  // the main body alone (without components), inertia about its CG
  Vec3 cg;              // the main body's CG in its own (grid) frame, m
  std::vector<HingedComponent> components;
};

struct ComponentState {
  double angle = 0.0;  // rad, absolute hinge angle (initial angle included)
  double rate = 0.0;   // rad/s
};

// Plain data, checkpointed exactly. For prescribed components angle and rate follow the profile.
struct MultibodyState {
  RigidBodyState main;
  std::vector<ComponentState> components;
};

// External loads (gravity excluded) on every body, each about its own CG, inertial axes.
struct ExternalLoads {
  Loads main;
  std::vector<Loads> components;
};

// What the main body exerts on a component through the hinge, in main-body axes: the force, and the moment
// about the hinge point. For a free hinge the moment's component along the axis is the hinge law's moment.
struct HingeReaction {
  Vec3 force;
  Vec3 moment;
};

struct MultibodyRate {
  RigidBodyRate main;
  std::vector<ComponentState> components;  // d angle / dt, d rate / dt
};

// Invariants of the whole system in the inertial frame.
struct SystemMomentum {
  double mass = 0.0;
  Vec3 cg;  // system CG position
  Vec3 cg_velocity;
  Vec3 linear;   // total linear momentum
  Vec3 angular;  // total angular momentum about the system CG
};

// Per-body geometry at a state (main-body axes unless said otherwise).
struct ComponentPose {
  Vec3 cg;       // component CG in the main-body frame
  Mat3 inertia;  // about its CG, main-body axes
};
ComponentPose component_pose(const HingedComponent& c, double angle);

// Sets each prescribed component's angle and rate to its profile at time t (initial angle included).
void apply_prescribed(const MultibodyDefinition& def, double t, MultibodyState& s);
// The initial state: main body as given, components at their initial angles (prescribed: profile at t).
MultibodyState initial_state(const MultibodyDefinition& def, const RigidBodyState& main, double t);

SystemMomentum system_momentum(const MultibodyDefinition& def, const MultibodyState& s);

class MultibodyIntegrator {
 public:
  MultibodyIntegrator(MultibodyDefinition def, GravityField gravity);

  const MultibodyDefinition& definition() const { return m_def; }
  const GravityField& gravity() const { return m_gravity; }

  // Advances s from t to t + dt. loads(t_stage, stage_state, ExternalLoads& out) fills the loads of each
  // stage; `out` arrives sized for this system and holding the previous stage's loads. With `held`, the main
  // body stays at rest in I (carriage, before release) and only free components move.
  template <class LoadsFn>
  void step(MultibodyState& s, double t, double dt, LoadsFn&& loads, bool held = false);
  // Loads frozen over the step (thesis §2.3.4).
  void step_frozen(MultibodyState& s, double t, double dt, const ExternalLoads& loads, bool held = false) {
    step(
        s, t, dt, [&](double, const MultibodyState&, ExternalLoads& out) { copy_loads(loads, out); }, held);
  }

  // The rates at one state and, if `reactions` is given (one per component), the hinge reactions.
  void evaluate(double t, const MultibodyState& s, const ExternalLoads& loads, bool held, MultibodyRate& out,
                HingeReaction* reactions = nullptr) {
    evaluate_in_phase(t, t, s, loads, held, out, reactions);
  }
  // The same, with the prescribed profiles in the phase that contains `phase_time` (see cycle_kinematics).
  void evaluate_in_phase(double t, double phase_time, const MultibodyState& s, const ExternalLoads& loads,
                         bool held, MultibodyRate& out, HingeReaction* reactions = nullptr);

  // An ExternalLoads sized for this system, all zero.
  ExternalLoads zero_loads() const;

 private:
  static void copy_loads(const ExternalLoads& from, ExternalLoads& to);
  template <class LoadsFn>
  void rk4(MultibodyState& s, double t, double h, LoadsFn& loads, bool held);
  void stage_state(const MultibodyState& s, const MultibodyRate& k, double h, MultibodyState& out) const;
  void finish_step(MultibodyState& s, double t_end, double h);

  MultibodyDefinition m_def;
  GravityField m_gravity;
  std::vector<double> m_breakpoints;  // sorted corners of all prescribed profiles
  std::vector<int> m_free_index;      // per component: its row in the system, or -1 when prescribed
  std::vector<Mat3> m_inertia0;       // component inertia in main-body axes at zero angle
  std::vector<Vec3> m_cg0;            // component CG in the main-body frame at zero angle
  int m_size = 6;
  // Workspace, sized once: the steps allocate nothing.
  std::vector<double> m_matrix, m_rhs;
  MultibodyRate m_k[4];
  MultibodyState m_stage;
  ExternalLoads m_loads;
};

template <class LoadsFn>
void MultibodyIntegrator::rk4(MultibodyState& s, double t, double h, LoadsFn& loads, bool held) {
  // The step lies within one phase of every profile (it is split at the corners): its midpoint names it.
  const double phase = t + 0.5 * h;
  loads(t, s, m_loads);
  evaluate_in_phase(t, phase, s, m_loads, held, m_k[0]);
  stage_state(s, m_k[0], 0.5 * h, m_stage);
  loads(t + 0.5 * h, m_stage, m_loads);
  evaluate_in_phase(t + 0.5 * h, phase, m_stage, m_loads, held, m_k[1]);
  stage_state(s, m_k[1], 0.5 * h, m_stage);
  loads(t + 0.5 * h, m_stage, m_loads);
  evaluate_in_phase(t + 0.5 * h, phase, m_stage, m_loads, held, m_k[2]);
  stage_state(s, m_k[2], h, m_stage);
  loads(t + h, m_stage, m_loads);
  evaluate_in_phase(t + h, phase, m_stage, m_loads, held, m_k[3]);
  finish_step(s, t + h, h);
}

template <class LoadsFn>
void MultibodyIntegrator::step(MultibodyState& s, double t, double dt, LoadsFn&& loads, bool held) {
  const double t_end = t + dt;
  // A corner closer than this to a step end is taken as on it (no sliver steps of round-off length).
  const double eps = 1e-9 * dt;
  double ta = t;
  for (const double b : m_breakpoints) {
    if (b <= ta + eps) continue;
    if (b >= t_end - eps) break;
    rk4(s, ta, b - ta, loads, held);
    ta = b;
  }
  rk4(s, ta, t_end - ta, loads, held);
}

}  // namespace freeflight::motion
