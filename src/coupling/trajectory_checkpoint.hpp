#pragma once
// The checkpoint of a trajectory run: everything that evolves (step count, each body's multibody state,
// release flag, ejector states and unwrapped roll), written exactly (motion/state_io.hpp), so that a run
// restarted from it continues bit for bit. The file is a checkpoint envelope (coupling/checkpoint_file.hpp:
// checksum, deck entries, atomic replacement keeping `<file>.prev`) around this payload, version 2:
//   meta | state bytes (motion/state_io.hpp): dt, bodies: n, then per body name, released, multibody
//   state, ejectors: n and their states, unwrapped roll.
// To add a field: bump trajectory_checkpoint_version and read it only when `version` is at least the new one.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/checkpoint_file.hpp"
#include "motion/ejector.hpp"
#include "motion/multibody.hpp"

namespace freeflight::coupling {

inline constexpr std::uint32_t trajectory_checkpoint_version = 2;

struct TrajectoryBodyCheckpoint {
  std::string name;
  bool released = false;
  motion::MultibodyState state;
  std::vector<motion::EjectorState> ejectors;
  double last_roll = 0.0;  // unwrapped telemetry roll, rad
};

struct TrajectoryCheckpoint {
  CheckpointMeta meta;  // meta.step is `step`; the writer fills it
  long step = 0;
  double dt = 0.0;  // to refuse a restart with another step (the time of step n is n dt)
  std::vector<TrajectoryBodyCheckpoint> bodies;
};

// Throws WriteError (the previous checkpoint intact) when it cannot be written.
void write_trajectory_checkpoint(const std::filesystem::path& file, const TrajectoryCheckpoint& c);
// Every file the writer may create for checkpoint `file` (itself, its temporary and the previous one
// kept), for the results folder's list of what freeflight wrote (RunContext::record_output).
std::vector<std::filesystem::path> trajectory_checkpoint_files(const std::filesystem::path& file);
// Throws InputError when the file (and its .prev) is missing, damaged, of another kind or out of range.
TrajectoryCheckpoint read_trajectory_checkpoint(const std::filesystem::path& file);

}  // namespace freeflight::coupling
