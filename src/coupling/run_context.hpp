#pragma once
// What a run needs from the program that starts it: where to write, how to report progress. The app
// layer fills it; runs in coupling/ use it and know nothing of terminals or command lines.

#include <filesystem>
#include <functional>
#include <string>

namespace freeflight::coupling {

// One progress report, sent once per step (never from inside a kernel).
struct ProgressInfo {
  long step = 0;                  // steps done so far
  long total_steps = -1;          // -1 when the end is a condition, not a count
  double time = 0.0;              // simulated time done, s (or non-dimensional for flow-only runs)
  double end_time = -1.0;         // -1 when unknown
  double residual = -1.0;         // L2 residual normalised by the first step's; -1 when not a flow run
  std::string note;               // short, e.g. "Mach 0.82  alt 9120 m"
  double residual_target = -1.0;  // the run stops once `residual` is at or below this; -1: no target
};

// Told the path of each file a run is about to create, before it creates it.
using OutputRecorder = std::function<void(const std::filesystem::path&)>;

struct RunContext {
  // Rank 0 writes shared files. The folder need not exist before the first record_output call.
  std::filesystem::path output_dir;
  // Every file a run creates in output_dir is given to this first (any rank may call it; the app records
  // on rank 0, so rank 0 names the files of every rank), so that the results folder's marker lists all
  // that freeflight wrote and `run --force` removes exactly those (app/results_folder.hpp). It may throw
  // (a file freeflight did not write is in the way): call it where a failure reaches every rank
  // (parallel::collectively). The first call makes the folder: everything before it must be checking.
  OutputRecorder record_output = [](const std::filesystem::path&) {};
  std::function<void(const ProgressInfo&)> progress = [](const ProgressInfo&) {};
  bool quiet = false;
  std::filesystem::path restart_from;  // a checkpoint file to continue from; empty for a fresh start
};

}  // namespace freeflight::coupling
