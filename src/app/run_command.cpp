#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <optional>

#include "app/commands.hpp"
#include "app/output_dir.hpp"
#include "app/progress_display.hpp"
#include "app/run_log.hpp"
#include "app/signal_handling.hpp"
#include "case/case.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stop_request.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/trajectory_run.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::app {

namespace {

// A path as a shell reads it back: quoted when it holds anything but plain characters.
std::string shell_word(const std::filesystem::path& p) {
  const std::string s = p.string();
  if (s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./+=:,@") ==
      std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// How a run ended, as run_command reports it.
struct Ending {
  std::string line;  // the stop reason ("converged: ...", "stopped at the ground: ...")
  int signal = 0;    // interrupted by
  bool already_finished = false;
  std::filesystem::path checkpoint;
};

}  // namespace

int run_command(const RunOptions& o) {
  // From here on Ctrl-C and SIGTERM stop the run after a step, with a checkpoint (before the run starts:
  // at once, having written nothing).
  StopOnSignals signals;
  // Everything the user wrote is checked before any file is made: bad input leaves nothing behind.
  const deck::Case c = deck::load_case(o.deck);
  const std::filesystem::path out = o.output.empty() ? default_output_dir(o.deck) : o.output;
  const bool restart = !o.restart.empty();
  if (restart && !std::filesystem::exists(o.restart))
    throw InputError(o.restart.string() + ": no such checkpoint");
  check_output_dir(out, o.force, restart);
  if (restart) {
    // The checkpoint too (kind, checksum, deck): a bad one exits 2 having written nothing, and a
    // restart of a finished run does nothing at all.
    const coupling::RestartCheck rc = c.type == deck::CaseType::flow
                                          ? coupling::check_flow_restart(*c.flow, o.restart)
                                          : coupling::check_trajectory_restart(*c.trajectory, o.restart);
    if (rc.finished) {
      log::info("{}: the run is already finished: {}; nothing to do", o.restart.string(), rc.finished_note);
      return static_cast<int>(ExitCode::success);
    }
  }
  if (parallel::any(stop_requested() != 0)) return exit_code_for_signal(stop_requested());
  // Every rank has checked the folder before rank 0 changes it (else a late rank finds rank 0's results
  // there, stops, and leaves rank 0 waiting), and a failure to prepare it stops every rank.
  parallel::barrier();

  parallel::collectively([&] {
    if (parallel::is_root()) prepare_output_dir(out, o.deck, o.force, restart);
  });
  std::optional<RunLog> run_log;  // rank 0's
  if (parallel::is_root()) run_log.emplace(out / "run.log");
  const auto finish = [&](int code) {
    if (run_log) run_log->close(code);
    return code;
  };
  log::info("{}", deck::summarize(c));

  ProgressDisplay display(isatty(fileno(stdout)) != 0);
  coupling::RunContext ctx;
  ctx.output_dir = out;
  ctx.quiet = o.quiet;
  ctx.restart_from = o.restart;
  // The live line is the display's; the run log gets a plain copy of it at most every 10 s of wall time.
  auto last_logged = std::chrono::steady_clock::now() - std::chrono::hours(1);
  if (parallel::is_root())
    ctx.progress = [&, quiet = o.quiet](const coupling::ProgressInfo& p) {
      if (!quiet) display.update(p);
      const auto now = std::chrono::steady_clock::now();
      if (now - last_logged < std::chrono::seconds(10)) return;
      last_logged = now;
      std::string line = p.total_steps > 0 ? fmt::format("step {}/{}", p.step, p.total_steps)
                                           : fmt::format("step {}", p.step);
      line += fmt::format("  t {:.6g}", p.time);
      if (p.residual >= 0.0) line += fmt::format("  res {:.3e}", p.residual);
      if (!p.note.empty()) line += "  " + p.note;
      log::copy_to_run_log(line);
    };

  Ending end;
  try {
    switch (c.type) {
      case deck::CaseType::flow: {
        const coupling::FlowResult r = coupling::run_flow(*c.flow, ctx);
        end = {r.stop_reason, r.interrupted_by, r.already_finished, r.checkpoint};
        break;
      }
      case deck::CaseType::trajectory: {
        const coupling::TrajectoryResult r = coupling::run_trajectory(*c.trajectory, ctx);
        end = {r.stop_note, r.interrupted_by, r.already_finished, r.checkpoint};
        break;
      }
    }
  } catch (const InputError& e) {
    display.finish();
    log::warn("error: {}", e.what());
    return finish(static_cast<int>(ExitCode::bad_input));
  } catch (const std::exception& e) {
    display.finish();
    log::warn("run failed{}: {}", dynamic_cast<const RunError*>(&e) ? "" : " (internal error)", e.what());
    return finish(static_cast<int>(ExitCode::run_failed));
  }
  display.finish();
  const std::string results = std::filesystem::absolute(out).lexically_normal().string();
  if (end.signal != 0) {
    std::string again =
        fmt::format("freeflight run {} --restart {}", shell_word(o.deck), shell_word(end.checkpoint));
    if (!o.output.empty()) again += " --output " + shell_word(o.output);
    if (parallel::size() > 1) again = fmt::format("mpirun -np {} ", parallel::size()) + again;
    log::warn("{}; the checkpoint is {}. To continue the run:\n  {}", end.line, end.checkpoint.string(),
              again);
    return finish(exit_code_for_signal(end.signal));
  }
  log::info("{}; results in {}", end.line, results);
  return finish(static_cast<int>(ExitCode::success));
}

int check_command(const std::filesystem::path& deck, bool quiet) {
  const deck::Case c = deck::load_case(deck);
  if (!quiet) log::info("{}\n{}: ok", deck::summarize(c), deck.string());
  return static_cast<int>(ExitCode::success);
}

}  // namespace freeflight::app
