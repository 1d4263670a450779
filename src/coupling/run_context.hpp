#pragma once
// What a run needs from the program that starts it: where to write, how to report progress. The app
// layer fills it; runs in coupling/ use it and know nothing of terminals or command lines.

#include <filesystem>
#include <functional>
#include <string>

namespace freeflight::coupling {

// One progress report, sent once per step (never from inside a kernel).
struct ProgressInfo {
  long step = 0;           // steps done so far
  long total_steps = -1;   // -1 when the end is a condition, not a count
  double time = 0.0;       // simulated time done, s (or non-dimensional for flow-only runs)
  double end_time = -1.0;  // -1 when unknown
  double residual = -1.0;  // L2 residual normalised by the first step's; -1 when not a flow run
  std::string note;        // short, e.g. "Mach 0.82  alt 9120 m"
};

struct RunContext {
  std::filesystem::path output_dir;  // exists and is empty when the run starts; rank 0 writes shared files
  std::function<void(const ProgressInfo&)> progress = [](const ProgressInfo&) {};
  bool quiet = false;
  std::filesystem::path restart_from;  // a checkpoint file to continue from; empty for a fresh start
};

}  // namespace freeflight::coupling
