// The run skeleton (coupling/run_loop.hpp) on its own: a scripted driver that logs every hook call, so
// each test reads the loop's order and decisions (output and checkpoint steps, progress position, stop
// request, redo, failure with the last good checkpoint, the WriteError note, the final files).
#include "coupling/run_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/stop_request.hpp"

namespace freeflight::coupling {
namespace {

// A run of `steps` steps that logs "hook:step" for each call. The script says what a step does.
struct ScriptedRun {
  long steps = 3;
  long done = 0;
  std::vector<std::string> log;
  std::vector<StepVerdict> verdicts;  // per attempt, good when the list is exhausted
  std::size_t attempt = 0;
  long stop_at = -1;       // converged (StepEnd::stop) after this step
  long signal_after = -1;  // a stop request arrives during this step
  long full_disk_at = -1;  // the checkpoint after this step fails with a WriteError

  void note(const std::string& hook) { log.push_back(hook + ":" + std::to_string(done)); }

  RunDriver driver() {
    RunDriver d;
    d.steps_done = [this] { return done; };
    d.open_histories = [this] { note("open"); };
    d.more_steps = [this] { return done < steps; };
    d.before_step = [this](long s) { note("before" + std::to_string(s)); };
    d.step = [this](long s) {
      note("step" + std::to_string(s));
      if (s == signal_after) request_stop(SIGTERM);
    };
    d.reduce = [this](const StepRequests& r) {
      StepAgreement a;
      a.stop_signal = r.stop_signal;
      a.checkpoint_due = r.checkpoint_due;
      a.verdict = attempt < verdicts.size() ? verdicts[attempt] : StepVerdict::good;
      ++attempt;
      if (a.verdict == StepVerdict::good) ++done;
      note("reduce");
      return a;
    };
    d.fail = [this] {
      note("fail");
      throw RunError("bad cell");
    };
    d.record = [this] {
      note("record");
      if (done == stop_at) return StepEnd::stop;
      return done >= steps ? StepEnd::last : StepEnd::go_on;
    };
    d.output = [this](long s) { note("output" + std::to_string(s)); };
    d.checkpoint = [this](CheckpointLevel level, const std::string& why) {
      note(std::string(level == CheckpointLevel::last_good ? "last_good" : "checkpoint") +
           (why.empty() ? "" : "(" + why + ")"));
      if (done == full_disk_at) throw WriteError("run.ckpt: cannot write: No space left on device");
      return GoodCheckpoint{"run.ckpt", done};
    };
    d.progress = [this] { note("progress"); };
    d.finish = [this] {
      note("finish");
      return std::string("steps");
    };
    return d;
  }
};

using Log = std::vector<std::string>;

TEST(RunLoop, EveryStepInOrderThenTheFinalOutputAndCheckpoint) {
  ScriptedRun r;
  r.steps = 2;
  RunSchedule s;
  const RunEnd end = run_loop(s, r.driver());
  EXPECT_EQ(r.log, (Log{"open:0", "before1:0", "step1:0", "reduce:1", "record:1", "progress:1", "before2:1",
                        "step2:1", "reduce:2", "record:2", "progress:2", "finish:2", "output2:2",
                        "checkpoint(steps):2"}));
  EXPECT_EQ(end.interrupted_by, 0);
  EXPECT_EQ(end.checkpoint.step, 2);
}

// Periodic output comes before the periodic checkpoint of the same step (a checkpoint stands for every
// file before it); the last step has only the final files; progress before or after the step's files.
TEST(RunLoop, OutputAndCheckpointStepsAndTheProgressPosition) {
  for (const ProgressAt at : {ProgressAt::before_files, ProgressAt::after_files}) {
    ScriptedRun r;
    r.steps = 4;
    RunSchedule s;
    s.output_at = {1};
    s.output_every = 2;
    s.checkpoint_every = 2;
    s.progress = at;
    run_loop(s, r.driver());
    const Log step2_before = {"record:2", "progress:2", "output2:2", "checkpoint:2"};
    const Log step2_after = {"record:2", "output2:2", "checkpoint:2", "progress:2"};
    const Log& step2 = at == ProgressAt::before_files ? step2_before : step2_after;
    const auto found = std::search(r.log.begin(), r.log.end(), step2.begin(), step2.end());
    EXPECT_NE(found, r.log.end());
    EXPECT_NE(std::find(r.log.begin(), r.log.end(), "output1:1"), r.log.end());
    // Step 4 is an output and a checkpoint step, but the last: once, as the final files.
    EXPECT_EQ(std::count(r.log.begin(), r.log.end(), "output4:4"), 1);
    EXPECT_EQ(std::count(r.log.begin(), r.log.end(), "checkpoint:4"), 0);
    EXPECT_EQ(r.log.back(), "checkpoint(steps):4");
  }
}

// A stop request during step 2 is read after it: step 2 is checkpointed without field output and the
// loop returns without the final files. On the last step it changes nothing.
TEST(RunLoop, AStopRequestCheckpointsTheStepAndEndsTheRun) {
  ScriptedRun r;
  r.steps = 5;
  r.signal_after = 2;
  RunSchedule s;
  s.output_every = 1;
  const RunEnd end = run_loop(s, r.driver());
  clear_stop_request();
  EXPECT_EQ(end.interrupted_by, SIGTERM);
  EXPECT_EQ(end.checkpoint.step, 2);
  const Log tail = {"record:2", "checkpoint:2", "progress:2"};
  EXPECT_TRUE(std::equal(tail.begin(), tail.end(), r.log.end() - 3)) << r.log.back();
  EXPECT_EQ(std::count(r.log.begin(), r.log.end(), "output2:2"), 0);
  EXPECT_EQ(std::count(r.log.begin(), r.log.end(), "finish:2"), 0);

  ScriptedRun last;
  last.steps = 2;
  last.signal_after = 2;
  const RunEnd e2 = run_loop(RunSchedule{}, last.driver());
  clear_stop_request();
  EXPECT_EQ(e2.interrupted_by, 0);
  EXPECT_EQ(last.log.back(), "checkpoint(steps):2");
}

// A redone step goes back to the top (nothing recorded); a failed one is checkpointed at its last good
// level and the driver's fail() throws.
TEST(RunLoop, RedoTakesTheStepAgainAndAFailureKeepsTheLastGoodCheckpoint) {
  ScriptedRun r;
  r.steps = 2;
  r.verdicts = {StepVerdict::redo, StepVerdict::good, StepVerdict::failed};
  try {
    run_loop(RunSchedule{}, r.driver());
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_STREQ(e.what(), "bad cell");
  }
  EXPECT_EQ(r.log,
            (Log{"open:0", "before1:0", "step1:0", "reduce:0", "before1:0", "step1:0", "reduce:1", "record:1",
                 "progress:1", "before2:1", "step2:1", "reduce:1", "last_good:1", "fail:1"}));
}

// A stop condition (converged) ends the loop at once: the final files and checkpoint follow.
TEST(RunLoop, AStopConditionEndsTheLoopWithTheFinalFiles) {
  ScriptedRun r;
  r.steps = 10;
  r.stop_at = 3;
  RunSchedule s;
  s.checkpoint_every = 3;
  run_loop(s, r.driver());
  EXPECT_EQ(r.done, 3);
  EXPECT_EQ(std::count(r.log.begin(), r.log.end(), "checkpoint:3"), 0);
  EXPECT_EQ(r.log.back(), "checkpoint(steps):3");
}

// A failed write names the last sound checkpoint (the restart's when the run wrote none yet).
TEST(RunLoop, AWriteErrorNamesTheGoodCheckpoint) {
  ScriptedRun r;
  r.steps = 6;
  r.full_disk_at = 4;
  RunSchedule s;
  s.checkpoint_every = 2;
  try {
    run_loop(s, r.driver());
    FAIL() << "no WriteError";
  } catch (const WriteError& e) {
    EXPECT_STREQ(e.what(),
                 "run.ckpt: cannot write: No space left on device; the checkpoint of step 2 in run.ckpt is "
                 "still good");
  }
  ScriptedRun first;
  first.full_disk_at = 1;
  RunSchedule every;
  every.checkpoint_every = 1;
  every.restart = {"old.ckpt", 0};
  try {
    run_loop(every, first.driver());
    FAIL() << "no WriteError";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("the checkpoint of step 0 in old.ckpt is still good"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(GoodCheckpoint{}.note(), "; no checkpoint had been written yet");
}

// The wall-clock checkpoint: with a tiny interval rank 0 asks for one after every step.
TEST(RunLoop, TheWallClockAsksForACheckpointAfterEveryStep) {
  ScriptedRun r;
  r.steps = 3;
  RunSchedule s;
  s.checkpoint_minutes = 1e-12;
  run_loop(s, r.driver());
  EXPECT_EQ(std::count(r.log.begin(), r.log.end(), "checkpoint:1"), 1);
  EXPECT_EQ(std::count(r.log.begin(), r.log.end(), "checkpoint:2"), 1);
}

}  // namespace
}  // namespace freeflight::coupling
