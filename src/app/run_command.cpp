#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "app/commands.hpp"
#include "app/peak_memory.hpp"
#include "app/progress_display.hpp"
#include "app/results_folder.hpp"
#include "app/run_checks.hpp"
#include "app/signal_handling.hpp"
#include "case/case.hpp"
#include "core/cpu_features.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stop_request.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/free_flight.hpp"
#include "coupling/trajectory_run.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::app {

namespace fs = std::filesystem;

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
  std::int64_t cells = 0;  // interior cells of the flow blocks this rank owned (0: no flow)
};

// The interior cells of the blocks this rank owned at the end of a flow run.
std::int64_t owned_cells(const coupling::FlowResult& r) {
  std::int64_t n = 0;
  for (const std::size_t b : r.distribution.local) {
    if (b >= r.blocks.size()) continue;
    const std::array<int, 3> c = r.blocks[b].cells();
    n += std::int64_t(c[0]) * c[1] * c[2];
  }
  return n;
}

}  // namespace

int run_command(const RunOptions& o) {
  // From here on Ctrl-C and SIGTERM stop the run after a step, with a checkpoint (before the run starts:
  // at once, having written nothing).
  stop_on_signals();
  // Everything the run reads is checked before any file is made, in this order: the deck, every grid,
  // the checkpoint to continue from (kind, checksum, deck), the results folder. Bad input leaves nothing
  // behind, and a restart of a finished run does nothing at all.
  const deck::Case c = deck::load_case(o.deck);
  // No run starts MPI itself: under a launcher it is running already (mpi_env.hpp), and a process no
  // launcher started is one rank, whose halo exchange has no peers and whose reductions are the identity:
  // it never calls MPI, and MPI_Init's 0.4-0.8 s would be most of a small flow run's start.
  const fs::path out = o.output.empty() ? default_output_dir(o.deck) : o.output;
  const bool restart = !o.restart.empty();
  parallel::collectively([&] {
    if (parallel::is_root()) check_grids(c);
  });
  if (restart) {
    coupling::RestartCheck rc;
    parallel::collectively([&] { rc = check_restart_checkpoint(c, o.restart); });
    if (rc.finished) {
      log::info("{}: the run is already finished: {}; nothing to do", o.restart.string(), rc.finished_note);
      return static_cast<int>(ExitCode::success);
    }
  }
  if (parallel::any(stop_requested() != 0)) return exit_code_for_signal(stop_requested());
  const FolderUse use = restart ? FolderUse::restart : (o.force ? FolderUse::replace : FolderUse::fresh);
  std::optional<ResultsFolder> folder;
  parallel::collectively([&] { folder.emplace(out, use, o.deck, c.input_files); });
  // Every rank has checked the folder before rank 0 changes it (else a late rank finds rank 0's results
  // there, stops, and leaves rank 0 waiting).
  parallel::barrier();

  log::start_run_log();  // the run log opens with the folder, at the run's first file
  log::run_log_line(fmt::format("freeflight {}, {}", FREEFLIGHT_VERSION, cpu::build_description()));
  log::info("{}", deck::summarize(c));
  ProgressDisplay display(console_progress(o.quiet), 5.0, stdout,
                          [](const std::string& line) { log::run_log_line(line); });
  coupling::RunContext ctx;
  ctx.output_dir = out;
  ctx.quiet = o.quiet;
  ctx.restart_from = o.restart;
  // The folder is made (or cleared) at the run's first file, after the run's own checks of its inputs.
  ctx.record_output = [&](const fs::path& f) {
    if (parallel::is_root()) folder->record(f);
  };
  if (parallel::is_root()) ctx.progress = [&](const coupling::ProgressInfo& p) { display.update(p); };

  Ending end;
  try {
    switch (c.type) {
      case deck::CaseType::flow: {
        const coupling::FlowResult r = coupling::run_flow(*c.flow, ctx);
        end = {r.stop_reason, r.interrupted_by, r.already_finished, r.checkpoint, owned_cells(r)};
        break;
      }
      case deck::CaseType::trajectory: {
        const coupling::TrajectoryResult r = coupling::run_trajectory(*c.trajectory, ctx);
        end = {r.stop_note, r.interrupted_by, r.already_finished, r.checkpoint};
        break;
      }
      case deck::CaseType::free_flight: {
        const coupling::FreeFlightResult r = coupling::run_free_flight(*c.free_flight, ctx);
        end = {r.stop_reason, r.flow.interrupted_by, r.flow.already_finished, r.flow.checkpoint,
               owned_cells(r.flow)};
        break;
      }
    }
  } catch (...) {
    display.finish();
    throw;
  }
  display.finish();
  parallel::collectively([&] {
    if (parallel::is_root()) folder->open();
  });
  const std::string results = fs::absolute(out).lexically_normal().string();
  // The memory the run took, near the run log's end (bench/memory reads it): peak RSS now, after the
  // output, which holds whole fields on rank 0.
  log::info("{}", memory_report(gather_rank_memory({peak_resident_bytes(), end.cells})));
  if (end.signal != 0) {
    std::string again =
        fmt::format("freeflight run {} --restart {}", shell_word(o.deck), shell_word(end.checkpoint));
    if (!o.output.empty()) again += " --output " + shell_word(o.output);
    if (parallel::size() > 1) again = fmt::format("mpirun -np {} ", parallel::size()) + again;
    log::warn("{}; the checkpoint is {}. To continue the run:\n  {}", end.line, end.checkpoint.string(),
              again);
    return exit_code_for_signal(end.signal);
  }
  log::info("{}; results in {}", end.line, results);
  return static_cast<int>(ExitCode::success);
}

int check_command(const fs::path& deck, bool quiet) {
  const deck::Case c = deck::load_case(deck);
  check_grids(c);
  if (!quiet) log::info("{}\n{}: ok", deck::summarize(c), deck.string());
  return static_cast<int>(ExitCode::success);
}

}  // namespace freeflight::app
