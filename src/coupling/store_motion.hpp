#pragma once
// One store's motion over a run, shared by the trajectory run (loads from tables) and the coupled free flight
// (loads from the flow, frozen over a step): the multibody state, the carriage hold until release, the
// ejectors, and the RK4 step split where the loads have corners or jumps (release, the ejectors' time
// breaks, the stroke levels an ejector reaches inside a step), so that the integrator keeps its order and
// both runs take exactly the same steps for the same loads.

#include <functional>
#include <memory>
#include <vector>

#include "coupling/trajectory_run.hpp"
#include "motion/ejector.hpp"
#include "motion/multibody.hpp"
#include "motion/telemetry_frame.hpp"

namespace freeflight::coupling {

// Loads of one RK4 stage besides the ejectors (table aerodynamics evaluated per stage): the main body's,
// inertial axes, about its CG. Empty: none.
using StageLoads = std::function<void(double t, const motion::RigidBodyState& s, motion::Loads& out)>;
// Loads frozen over a piece of a step, evaluated at the piece's start state (table aerodynamics once a
// step; the flow's loads): the main body's and every component's. Empty: none.
using PieceLoads = std::function<void(const motion::MultibodyState& s, motion::ExternalLoads& out)>;

class StoreMotion {
 public:
  // `gravity`: the field of the run (altitude from the first body's release CG).
  StoreMotion(const TrajectoryBody& cfg, const motion::GravityField& gravity);

  const TrajectoryBody& config() const { return *m_cfg; }
  const motion::MultibodyIntegrator& integrator() const { return *m_integ; }
  const motion::MultibodyState& state() const { return m_state; }
  bool released() const { return m_released; }
  const std::vector<motion::EjectorState>& ejectors() const { return m_ejectors; }
  // The release CG (inertial, m).
  const Vec3& release_cg() const { return m_release_cg; }

  // Restores a checkpointed or saved state.
  void set(bool released, const motion::MultibodyState& s, const std::vector<motion::EjectorState>& ejectors);

  // Released now: the release velocity and rates, the ejectors started at the current pose.
  void release();

  // Advances from t to t1 (the body's clock, on which release_time lies), split at release and at the
  // ejectors' time breaks; releases the body when release_time falls in [t, t1] (at the step's end when
  // it is t1).
  void step(double t, double t1, const StageLoads& stage, const PieceLoads& piece);

  // Adds the ejectors' loads at state s and time t to l, one by one (none while held), inertial axes,
  // about the CG.
  void add_ejector_loads(const motion::RigidBodyState& s, double t, motion::Loads& l) const;
  // One ejector's telemetry at the current state and time t.
  EjectorTelemetry ejector_telemetry(std::size_t e, double t) const;

  // The telemetry's input at the current state and time t (s), with the external loads `l` (inertial axes,
  // about the CG), the free stream and the air at the store's altitude.
  motion::TelemetryInput telemetry_input(double t, const motion::Loads& l, const Vec3& air_velocity,
                                         const motion::AtmosphereState& air) const;

  // Whether the state is finite.
  bool finite() const;

 private:
  void advance(double t0, double t1, const StageLoads& stage, const PieceLoads& piece);

  const TrajectoryBody* m_cfg;
  std::unique_ptr<motion::MultibodyIntegrator> m_integ;
  motion::MultibodyState m_state;
  bool m_released = false;
  std::vector<motion::EjectorState> m_ejectors;
  Vec3 m_release_cg;
  motion::ExternalLoads m_frozen;  // the piece's frozen loads (workspace)
};

}  // namespace freeflight::coupling
