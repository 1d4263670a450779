#pragma once
// A trajectory run (issue 4 item 8): stores in free flight on a load source that is not the flow solver —
// none (vacuum) or the aerodynamic-coefficient tables — integrated by the (6+)DOF until a stop condition.
// Writes telemetry_<body>.csv (coupling/telemetry_writer.hpp) and checkpoint.bin to the run's output
// directory; a run restarted from a checkpoint continues bit for bit.

#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "coupling/deck_fingerprint.hpp"
#include "coupling/run_context.hpp"
#include "coupling/telemetry_writer.hpp"
#include "motion/aero_model.hpp"
#include "motion/atmosphere.hpp"
#include "motion/ejector.hpp"
#include "motion/gravity.hpp"
#include "motion/multibody.hpp"

namespace freeflight::coupling {

// The load source of a body (issue 4 item 3). The flow solver plugs in later as a third kind.
enum class LoadSource { none, aero_table };
// When table loads are evaluated: at every RK4 stage (default; a lag-free function of the state), or once
// per step and frozen over it (Beggar's treatment of flow-solver loads, thesis §2.3.4).
enum class AeroUpdate { per_stage, per_step };
inline constexpr EnumName<LoadSource> load_source_names[] = {{LoadSource::none, "none"},
                                                             {LoadSource::aero_table, "table"}};
constexpr std::span<const EnumName<LoadSource>> enum_names(LoadSource) { return load_source_names; }
inline constexpr EnumName<AeroUpdate> aero_update_names[] = {{AeroUpdate::per_stage, "stage"},
                                                             {AeroUpdate::per_step, "step"}};
constexpr std::span<const EnumName<AeroUpdate>> enum_names(AeroUpdate) { return aero_update_names; }

struct TrajectoryBody {
  motion::MultibodyDefinition body;  // name, main mass properties and CG, hinged components
  // Pose at release: the body frame's origin in the inertial (CFD) frame and the attitude body -> inertial.
  Vec3 origin;
  Quat attitude;
  // Motion given at release (before it the carriage holds the store at rest in the inertial frame).
  Vec3 velocity;              // CG velocity in the inertial frame, m/s
  Vec3 omega;                 // body axes, rad/s
  double release_time = 0.0;  // s
  std::vector<motion::Ejector> ejectors;
  LoadSource loads = LoadSource::none;
  AeroUpdate aero_update = AeroUpdate::per_stage;
  motion::AeroTable aero_table;
  motion::AeroReference aero_reference;
};

struct TrajectoryConfig {
  std::string name = "trajectory";
  std::vector<TrajectoryBody> bodies;
  motion::Atmosphere atmosphere;  // model and release altitude (of the first body's CG)
  motion::Gravity gravity;
  Vec3 air_velocity;  // the free stream: the air's velocity in the inertial frame, m/s
  double mach = 0.0, alpha = 0.0, beta = 0.0;  // how the free stream was given, for summaries (rad)
  double dt = 1e-3;                            // s
  double end_time = 10.0;                      // s
  bool stop_at_ground = true;                  // stop when a body's CG altitude reaches 0
  double stop_below_mach = -1.0;               // stop when a released body's Mach falls below; < 0: never
  TelemetryUnits units = TelemetryUnits::si;
  long telemetry_every = 1;          // steps between telemetry rows
  long checkpoint_every = 0;         // steps between checkpoints; 0: only at the end
  double checkpoint_minutes = 10.0;  // and after a step ending this much wall time after the last; 0: never
};

struct TrajectoryResult {
  long steps = 0;
  double time = 0.0;
  std::string stop_reason;        // "end time", "ground", "Mach below ...", "interrupted"; see stop_note
  std::string stop_note;          // one line for the end of the run: why it stopped, and at ground the impact
  double impact_time = -1.0;      // s, at the ground (interpolated within the last step); -1: no impact
  double impact_speed = -1.0;     // m/s, the first body's inertial speed at the last step
  int interrupted_by = 0;         // the signal that stopped it (core/stop_request.hpp), 0 when none
  bool already_finished = false;  // a restart of a finished run: nothing was done or written
  std::filesystem::path checkpoint;
};

// Runs to a stop condition. Throws RunError (the last good state kept in checkpoint.bin) when the state
// stops being finite, InputError when the restart checkpoint does not belong to this configuration.
TrajectoryResult run_trajectory(const TrajectoryConfig& config, const RunContext& context);

// Checks a restart of `config` from `checkpoint` without writing anything (InputError when it is unusable
// or from a run of another deck, naming what differs).
RestartCheck check_trajectory_restart(const TrajectoryConfig& config,
                                      const std::filesystem::path& checkpoint);

// The file the run writes its checkpoints to.
std::filesystem::path trajectory_checkpoint_file(const std::filesystem::path& output_dir);

// A few lines for `freeflight check` and the start of a run.
std::string summarize(const TrajectoryConfig& config);

// The free stream for a flight speed and angles: the air moves along +x turned by the angle of attack
// (flow from below: +y) and the sideslip (flow from the right wing: +z, z being out of the left wing).
Vec3 free_stream_velocity(double speed, double alpha, double beta);

}  // namespace freeflight::coupling
