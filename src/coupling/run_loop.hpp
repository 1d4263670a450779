#pragma once
// The one time loop of every run (flow, trajectory, and next the coupled free flight): per step
//
//     before_step -> step -> reduce -> [failure: last good checkpoint, throw | redo] -> record
//       -> output -> checkpoint -> progress -> stop
//
// (progress ahead of output where the run asks for it: ProgressAt) and after the last step the final
// output and checkpoint. The last step writes only those: no periodic output or checkpoint, and a stop
// request that arrives with it changes nothing.
//
// The loop takes the decisions that every run takes alike: the stop request (SIGINT / SIGTERM,
// core/stop_request.hpp) and the wall-clock checkpoint, both agreed over the ranks in the step's reduction
// so every rank stops or checkpoints after the same step; the output and checkpoint steps; a failed
// step's last good checkpoint; a WriteError (full disk) annotated with the last sound checkpoint; the
// final output and checkpoint. What a run steps, reduces, writes and reports is its driver's: a plain
// struct of hooks, each called once per step at most (never from a kernel), so a std::function costs
// nothing that shows.
//
// Output comes before the checkpoint of the same step: a checkpoint stands for every file written before
// it, so a restart from it never misses an output (histories likewise reach the disk first).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace freeflight::coupling {

// The last sound checkpoint: a write that fails never replaces it, and the WriteError names it.
struct GoodCheckpoint {
  std::filesystem::path file;
  long step = -1;  // -1: none written yet
  // "; the checkpoint of step N in FILE is still good" or "; no checkpoint had been written yet".
  std::string note() const;
};

// "SIGINT", "SIGTERM" or "a signal".
const char* signal_name(int signal);

// Where a run reports a step's progress: as soon as the step is known (the flow run: its residual, before
// the step's files), or once the step's files and checkpoint are written (the trajectory run).
enum class ProgressAt { before_files, after_files };

// The run's decisions by step number and wall clock.
struct RunSchedule {
  std::vector<long> output_at;      // field output after these steps (the last step's is the final one)
  long output_every = 0;            // and every so many steps (0: never)
  long checkpoint_every = 0;        // a checkpoint every so many steps (0: none but the final)
  double checkpoint_minutes = 0.0;  // and after a step ending this long after the last checkpoint (0: never)
  ProgressAt progress = ProgressAt::after_files;
  GoodCheckpoint restart;  // a restart's checkpoint: the good one until the run writes its own
};

// One rank's view after a step, before the reduction agrees on it.
struct StepRequests {
  int stop_signal = 0;          // a pending stop request (core/stop_request.hpp), 0: none
  bool checkpoint_due = false;  // rank 0's wall clock says a checkpoint is due (false on other ranks)
};

enum class StepVerdict {
  good,    // the step is done and counted
  redo,    // the step failed and the driver has set it up to be taken again (the flow run's CFL cut)
  failed,  // the step failed for good: the driver has gone back to the last good state
};

// What every rank agrees on after a step.
struct StepAgreement {
  StepVerdict verdict = StepVerdict::good;
  int stop_signal = 0;
  bool checkpoint_due = false;
};

// How a good step leaves the run.
enum class StepEnd {
  go_on,  // more steps to take
  last,   // the step count ends here: no periodic files, the loop asks more_steps() again
  stop,   // a stop condition (converged, ground, Mach): the loop ends now
};

// Which state a checkpoint holds.
enum class CheckpointLevel {
  current,    // the state after the last good step
  last_good,  // after a failed step: the state it started from (the driver knows where that is)
};

// The run's hooks, in the order the loop calls them. Hooks marked "may be empty" are skipped when unset.
struct RunDriver {
  // Steps done so far (counting those before a restart).
  std::function<long()> steps_done;
  // Once, before the first step: opens the histories (each file recorded first). Inside the WriteError
  // guard. May be empty.
  std::function<void()> open_histories;
  // Before each step: whether there is one to take (false: the loop ends; the driver says why in finish).
  std::function<bool()> more_steps;
  // Slot for what the step needs set first; `step` is the step about to be taken (steps_done() + 1). The
  // integrator's place for frame C (V_C, X_C) and the grid poses of the step, from the pose sources or
  // the 6-DOF. May be empty.
  std::function<void(long step)> before_step;
  // Takes the step. A failure a rank finds (a bad cell, an exception) is kept for `reduce`, not thrown,
  // so that every rank learns of it in the same collective call; a RunError that every rank finds alike
  // may be kept the same way.
  std::function<void(long step)> step;
  // The step's one reduction over the ranks: the driver's own data (residual sums, failures; the
  // integrator's slot for the body loads) together with this rank's requests. Returns what every rank
  // agrees on; a `failed` or `redo` verdict has the driver's state back at the step's start.
  std::function<StepAgreement(const StepRequests&)> reduce;
  // After a failed step and its last-good checkpoint: throws the failure's RunError, naming the
  // checkpoint (the loop throws a plain RunError if it returns).
  std::function<void()> fail;
  // After a good step: the step's history rows (residuals; the integrator's slot for the loads rows),
  // each reaching the file at once; says whether the run ends here.
  std::function<StepEnd()> record;
  // Field output of a step (the integrator's slot for the surface output with the fields). May be empty:
  // a run without field output.
  std::function<void(long step)> output;
  // Writes a checkpoint tagged `stop_reason` ("" while the run goes on), histories synced first; returns
  // it as the new good checkpoint.
  std::function<GoodCheckpoint(CheckpointLevel level, const std::string& stop_reason)> checkpoint;
  // Reports the step just done (RunContext::progress).
  std::function<void()> progress;
  // After the loop, unless interrupted: the driver's stop reason, which tags the final checkpoint; the
  // final output (when `output` is set) and checkpoint follow.
  std::function<std::string()> finish;
};

struct RunEnd {
  int interrupted_by = 0;     // the agreed stop signal that ended the run, 0: it ran to its end
  GoodCheckpoint checkpoint;  // the last checkpoint written (the restart's when none was)
};

// Runs the loop; collective (every rank calls it with its driver). A WriteError from any hook comes out
// with the good checkpoint's note appended.
RunEnd run_loop(const RunSchedule& schedule, const RunDriver& driver);

}  // namespace freeflight::coupling
