#include <unistd.h>

#include <cstdio>

#include "app/commands.hpp"
#include "app/output_dir.hpp"
#include "app/progress_display.hpp"
#include "case/case.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/trajectory_run.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::app {

int run_command(const RunOptions& o) {
  // Everything the user wrote is checked before any file is made: bad input leaves nothing behind.
  const deck::Case c = deck::load_case(o.deck);
  const std::filesystem::path out = o.output.empty() ? default_output_dir(o.deck) : o.output;
  const bool restart = !o.restart.empty();
  if (restart && !std::filesystem::exists(o.restart))
    throw InputError(o.restart.string() + ": no such checkpoint");
  check_output_dir(out, o.force, restart);
  // Every rank has checked the folder before rank 0 changes it (else a late rank finds rank 0's results
  // there, stops, and leaves rank 0 waiting), and a failure to prepare it stops every rank.
  parallel::barrier();

  log::info("{}", deck::summarize(c));
  parallel::collectively([&] {
    if (parallel::is_root()) prepare_output_dir(out, o.deck, o.force, restart);
  });

  ProgressDisplay display(isatty(fileno(stdout)) != 0);
  coupling::RunContext ctx;
  ctx.output_dir = out;
  ctx.quiet = o.quiet;
  ctx.restart_from = o.restart;
  if (!o.quiet && parallel::is_root())
    ctx.progress = [&](const coupling::ProgressInfo& p) { display.update(p); };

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
  log::info("results in {}", std::filesystem::absolute(out).lexically_normal().string());
  return static_cast<int>(ExitCode::success);
}

int check_command(const std::filesystem::path& deck, bool quiet) {
  const deck::Case c = deck::load_case(deck);
  if (!quiet) log::info("{}\n{}: ok", deck::summarize(c), deck.string());
  return static_cast<int>(ExitCode::success);
}

}  // namespace freeflight::app
