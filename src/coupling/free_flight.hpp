#pragma once
// A coupled free flight (issue 11; DESIGN.md "The pinned mode, precisely", "(6+)DOF"; thesis §2.3, §3.1.3,
// §3.3-3.4): stores whose motion the flow's loads drive, each step
//
//     move bodies (RK4 over the step, loads frozen, gravity per stage) -> poses in I and in C -> grid
//     motion -> overset assembly -> Newton sub-iterations -> loads -> telemetry
//
// in the translating mode (frame C = I: the store falls through a tall background) or the pinned mode
// (frame C follows the store's CG: the background holds still and takes V_C as grid speed), on one code
// path (coupling/free_flight_run.cpp drives coupling/flow_run.cpp through its FlowMotionHooks).
//
// Units. The flow is non-dimensional (core/reference_scales.hpp; a free flight is always dimensional); the
// motion is SI, as in a trajectory run: every TrajectoryBody here is in m, kg, s, rad, expressed in the
// inertial (CFD) frame I = the flow grids' frame scaled to metres (x* = x / L_ref), y up, gravity along
// -y. A body frame is its grids' reference frame (the grid coordinates as read or generated, in metres):
// the pose x_I = R x_body + origin maps it into I.
//
// Time line. Flow time t (FlowRunState) runs from the first step. A captive phase (the store held at its
// carriage pose, CaptiveConfig) comes first unless it is off; flight time tau = t - t_captive_end (s)
// starts when it ends. Each store is held until tau = its release_time, then released with its
// release velocity and rates and its ejectors. The run ends at tau = end_time, at the ground, or at the
// step limit of [time] steps.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/telemetry_writer.hpp"
#include "coupling/trajectory_run.hpp"
#include "motion/atmosphere.hpp"
#include "motion/gravity.hpp"

namespace freeflight::coupling {

enum class FreeFlightMode { translating, pinned };
inline constexpr EnumName<FreeFlightMode> free_flight_mode_names[] = {
    {FreeFlightMode::translating, "translating"}, {FreeFlightMode::pinned, "pinned"}};
constexpr std::span<const EnumName<FreeFlightMode>> enum_names(FreeFlightMode) {
  return free_flight_mode_names;
}

// When the motion sees the loads: once per step, frozen over it (Beggar), or after every Newton
// sub-iteration, re-integrated over the step from its start with the loads averaged between the step's
// start and the latest iterate (a predictor-corrector for light bodies).
enum class MotionUpdate { per_step, per_sub_iteration };
inline constexpr EnumName<MotionUpdate> motion_update_names[] = {{MotionUpdate::per_step, "step"},
                                                                 {MotionUpdate::per_sub_iteration, "newton"}};
constexpr std::span<const EnumName<MotionUpdate>> enum_names(MotionUpdate) { return motion_update_names; }

// One store: a main body and its hinged components (TrajectoryBody: `loads` is LoadSource::none, the
// flow gives them), and which flow bodies (FlowConfig::bodies) carry their grids.
struct FreeFlightStore {
  TrajectoryBody motion;  // SI; origin/attitude: the carriage pose in I; release_time: flight time, s
  int flow_body = -1;     // the main body's grids and loads (FlowConfig::bodies index)
  // Per motion.body.components entry: the flow body of its grids, -1 when it has none (mass only: its
  // loads are zero). A component's flow body has the component's CG (body frame at zero hinge angle,
  // grid units) as its reference point; its grids are in the main body's frame at zero hinge angle
  // (HingedComponent::mount is the identity).
  std::vector<int> component_flow_body;
  // Translating mode, a generated translating background: its uniform core and the sphere about the CG
  // it was sized to hold, in metres in I; the run warns once the sphere leaves the core.
  std::optional<BackgroundCore> translating_core;
};

// The captive (static) solution before release (thesis §3.3.3, Tables 8 and 16): the store held while the
// flow settles under the [time] schedule (its dt and Newton ramp), until the standard deviation of every
// load component of every store's main body over the last `window` steps is at most its limit.
struct CaptiveConfig {
  bool enabled = false;
  long window = 100;      // steps
  long min_steps = 0;     // the phase lasts at least this many steps (0: until converged)
  long max_steps = 1000;  // not converged by then: the run stops (exit 3, checkpoint kept)
  Vec3 force_limit{};     // N, per body axis (x, y, z)
  Vec3 moment_limit{};    // N m, per body axis, about the CG
};

struct FreeFlightConfig {
  // The grids, numerics, [time] (dt in flow units; the integrator bdf2), output, bodies (their pose
  // sources FixedPose: the 6-DOF drives them) and frame (pinned: follow_body = the first store's
  // flow_body; translating: at rest, C = I).
  FlowConfig flow;
  std::vector<FreeFlightStore> stores;
  FreeFlightMode mode = FreeFlightMode::pinned;
  MotionUpdate motion_update = MotionUpdate::per_step;
  motion::Atmosphere atmosphere;  // constant (Beggar) or us1976; release_altitude: [freestream] altitude
  motion::Gravity gravity;
  Vec3 air_velocity;  // the free stream: the air's velocity in I, m/s
  CaptiveConfig captive;
  // false: the flow's loads are computed and written but not applied (ballistic motion under gravity and
  // the ejectors: the trajectory mode's answer with loads "none", same integrator, same steps).
  bool apply_loads = true;
  // A flow checkpoint (of a flow or free-flight run on the same grids) whose Q^n and Q^{n-1} start this
  // run (a converged captive solution); empty: the uniform free stream.
  std::filesystem::path initial_solution;
  double end_time = 1.0;  // s of flight time
  bool stop_at_ground = true;
  TelemetryUnits units = TelemetryUnits::si;
  long telemetry_every = 1;  // steps between telemetry rows
  long snapshot_every = 0;   // field output every so many steps of flight (0: [output] only)
};

struct FreeFlightResult {
  FlowResult flow;
  double flight_time = 0.0;  // s, at the end
  long captive_steps = 0;    // steps of the captive phase (0: none)
  std::string stop_reason;
  double coupling_seconds = 0.0;  // wall time of loads, motion, poses and assembly
};

// The kinematics of a store's main body (component -1) or of one of its components in I, non-dimensional
// (as FrameState::inertial holds them): the pose maps the body's grid (its reference coordinates, non-
// dimensional) into I; a component's is the main body's pose times its hinge transform (thesis eq. 36: the
// store's translation enters once), its angular velocity the main body's plus the hinge rate about the
// hinge axis.
motion::BodyKinematics store_body_kinematics(const motion::MultibodyDefinition& def,
                                             const motion::MultibodyState& s, int component,
                                             const ReferenceScales& scales);

// Runs the case (collective). Throws RunError (checkpoint kept) and InputError as run_flow does.
FreeFlightResult run_free_flight(const FreeFlightConfig& cfg, const RunContext& ctx);

// Checks a restart without writing anything (InputError naming what differs).
RestartCheck check_free_flight_restart(const FreeFlightConfig& cfg, const std::filesystem::path& checkpoint);

// A few lines for `freeflight check` and the start of a run.
std::string summarize(const FreeFlightConfig& cfg);

// The per-body motion history in the CFD frame (thesis Tables 10 and 13): dir/motion_<body>.csv. Columns:
//   step, time_s (flow), flight_time_s, x_m y_m z_m (CG in I), vx_m_s vy_m_s vz_m_s (CG velocity in I),
//   phi_deg theta_deg psi_deg (roll, pitch, yaw of the body about the CFD axes x, z, y: 3-2-1 Euler angles
//   of the attitude body -> I in the CFD axes order z-y-x),
//   p_deg_s q_deg_s r_deg_s (omega, CFD body axes x, y, z), XC_m YC_m ZC_m, VCx_m_s VCy_m_s VCz_m_s
//   (frame C), Fx_N Fy_N Fz_N Mx_N_m My_N_m Mz_N_m (flow loads, I axes, about the CG), mach (relative to
//   the air), altitude_m, phase (0 captive, 1 held, 2 free), rho_inf_kg_m3 p_inf_Pa (the far field the
//   flow solved the step with: the release air, or the 1976 air at the first store's altitude), then per
//   component hinge_<name>_deg, hinge_<name>_rate_deg_s, hinge_<name>_moment_N_m (the flow's moment about
//   its hinge axis). Imperial units (TelemetryUnits::imperial) write ft, ft/s, lbf, ft_lbf, slug_ft3,
//   lbf_ft2 instead.
std::filesystem::path motion_history_file(const std::filesystem::path& dir, const std::string& body_name);

}  // namespace freeflight::coupling
