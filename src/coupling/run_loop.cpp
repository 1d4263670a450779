#include "coupling/run_loop.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <csignal>

#include "core/error.hpp"
#include "core/stop_request.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {

std::string GoodCheckpoint::note() const {
  return step < 0 ? std::string("; no checkpoint had been written yet")
                  : fmt::format("; the checkpoint of step {} in {} is still good", step, file.string());
}

const char* signal_name(int s) { return s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "a signal"; }

namespace {

bool output_due(const RunSchedule& s, long step) {
  return std::find(s.output_at.begin(), s.output_at.end(), step) != s.output_at.end() ||
         (s.output_every > 0 && step % s.output_every == 0);
}

}  // namespace

RunEnd run_loop(const RunSchedule& schedule, const RunDriver& d) {
  using clock = std::chrono::steady_clock;
  RunEnd end;
  end.checkpoint = schedule.restart;
  auto last_checkpoint = clock::now();
  const auto checkpoint = [&](CheckpointLevel level, const std::string& stop_reason) {
    end.checkpoint = d.checkpoint(level, stop_reason);
    last_checkpoint = clock::now();
  };
  try {
    if (d.open_histories) d.open_histories();
    while (d.more_steps()) {
      const long step = d.steps_done() + 1;
      if (d.before_step) d.before_step(step);
      d.step(step);
      // The stop request and rank 0's wall-clock checkpoint decision travel in the step's one reduction,
      // so every rank stops, or checkpoints, after the same step.
      const double minutes = std::chrono::duration<double>(clock::now() - last_checkpoint).count() / 60.0;
      StepRequests requests;
      requests.stop_signal = stop_requested();
      requests.checkpoint_due =
          parallel::is_root() && schedule.checkpoint_minutes > 0.0 && minutes >= schedule.checkpoint_minutes;
      const StepAgreement agreed = d.reduce(requests);
      if (agreed.verdict == StepVerdict::redo) continue;
      if (agreed.verdict == StepVerdict::failed) {
        checkpoint(CheckpointLevel::last_good, "");
        d.fail();
        throw RunError("a step failed but no rank reported it");  // a driver's fail() always throws
      }
      const StepEnd how = d.record();
      const long done = d.steps_done();
      // On the last step a stop request changes nothing: the run ends with its final files anyway.
      const bool finishing = how != StepEnd::go_on;
      const bool interrupt = agreed.stop_signal != 0 && !finishing;
      if (schedule.progress == ProgressAt::before_files) d.progress();
      if (!finishing) {
        // Interrupted: the step is kept in a checkpoint, without field output (a restart goes on).
        if (!interrupt && d.output && output_due(schedule, done)) d.output(done);
        if (interrupt || agreed.checkpoint_due ||
            (schedule.checkpoint_every > 0 && done % schedule.checkpoint_every == 0))
          checkpoint(CheckpointLevel::current, "");
      }
      if (schedule.progress == ProgressAt::after_files) d.progress();
      if (interrupt) {
        end.interrupted_by = agreed.stop_signal;
        return end;
      }
      if (how == StepEnd::stop) break;
    }
    const std::string stop_reason = d.finish();
    if (d.output) d.output(d.steps_done());
    checkpoint(CheckpointLevel::current, stop_reason);
  } catch (const WriteError& e) {
    throw WriteError(e.what() + end.checkpoint.note());
  }
  return end;
}

}  // namespace freeflight::coupling
