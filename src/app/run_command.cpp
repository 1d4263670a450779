#include <filesystem>
#include <optional>

#include "app/commands.hpp"
#include "app/progress_display.hpp"
#include "app/results_folder.hpp"
#include "app/run_checks.hpp"
#include "case/case.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/trajectory_run.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::app {

namespace fs = std::filesystem;

int run_command(const RunOptions& o) {
  // Everything the run reads is checked before any file is made, in this order: the deck, every grid,
  // the checkpoint to continue from, the results folder. Bad input leaves nothing behind.
  const deck::Case c = deck::load_case(o.deck);
  const fs::path out = o.output.empty() ? default_output_dir(o.deck) : o.output;
  const bool restart = !o.restart.empty();
  parallel::collectively([&] {
    if (!parallel::is_root()) return;
    check_grids(c);
    if (restart) check_restart_checkpoint(c, o.restart);
  });
  const FolderUse use = restart ? FolderUse::restart : (o.force ? FolderUse::replace : FolderUse::fresh);
  std::optional<ResultsFolder> folder;
  parallel::collectively([&] { folder.emplace(out, use, o.deck, c.input_files); });
  // Every rank has checked the folder before rank 0 changes it (else a late rank finds rank 0's results
  // there, stops, and leaves rank 0 waiting).
  parallel::barrier();

  log::start_run_log();  // the run log opens with the folder, at the run's first file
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

  try {
    switch (c.type) {
      case deck::CaseType::flow:
        coupling::run_flow(*c.flow, ctx);
        break;
      case deck::CaseType::trajectory:
        coupling::run_trajectory(*c.trajectory, ctx);
        break;
    }
  } catch (...) {
    display.finish();
    throw;
  }
  display.finish();
  parallel::collectively([&] {
    if (parallel::is_root()) folder->open();
  });
  log::info("results in {}", fs::absolute(out).lexically_normal().string());
  return static_cast<int>(ExitCode::success);
}

int check_command(const fs::path& deck, bool quiet) {
  const deck::Case c = deck::load_case(deck);
  check_grids(c);
  if (!quiet) log::info("{}\n{}: ok", deck::summarize(c), deck.string());
  return static_cast<int>(ExitCode::success);
}

}  // namespace freeflight::app
