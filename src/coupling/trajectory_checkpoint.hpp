#pragma once
// The checkpoint of a trajectory run: everything that evolves (step count, each body's multibody state,
// release flag, ejector states and unwrapped roll), written exactly (motion/state_io.hpp), so that a run
// restarted from it continues bit for bit. Written to a temporary file and renamed, so a crash while
// writing never leaves a torn checkpoint.

#include <filesystem>
#include <string>
#include <vector>

#include "motion/ejector.hpp"
#include "motion/multibody.hpp"

namespace freeflight::coupling {

struct TrajectoryBodyCheckpoint {
  std::string name;
  bool released = false;
  motion::MultibodyState state;
  std::vector<motion::EjectorState> ejectors;
  double last_roll = 0.0;  // unwrapped telemetry roll, rad
};

struct TrajectoryCheckpoint {
  long step = 0;
  double dt = 0.0;  // to refuse a restart with another step (the time of step n is n dt)
  std::vector<TrajectoryBodyCheckpoint> bodies;
};

void write_trajectory_checkpoint(const std::filesystem::path& file, const TrajectoryCheckpoint& c);
// Every file the writer may create for checkpoint `file` (itself and its temporary), for the results
// folder's list of what freeflight wrote (RunContext::record_output).
std::vector<std::filesystem::path> trajectory_checkpoint_files(const std::filesystem::path& file);
// Throws InputError when the file is missing, not a trajectory checkpoint, or truncated.
TrajectoryCheckpoint read_trajectory_checkpoint(const std::filesystem::path& file);

}  // namespace freeflight::coupling
