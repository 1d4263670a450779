#include "app/cli.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <new>
#include <string>
#include <string_view>

#include "app/commands.hpp"
#include "app/passive_waiting.hpp"
#include "core/cpu_features.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "flow/thread_count.hpp"
#include "parallel/mpi_env.hpp"

#ifndef FREEFLIGHT_VERSION
#define FREEFLIGHT_VERSION "unknown"
#endif

namespace freeflight::app {

namespace {

int dispatch(int argc, char** argv) {
  CLI::App app{"freeflight: aircraft store free-flight simulation (implicit overset CFD + 6+DOF)",
               "freeflight"};
  app.require_subcommand(1);
  app.set_version_flag("--version",
                       std::string("freeflight ") + FREEFLIGHT_VERSION + ", " + cpu::build_description());
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "print only errors");

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "run a case deck: flow, trajectory or free flight");
  run_cmd->add_option("case", run.deck, "the case deck (.toml)")->required();
  run_cmd->add_option("-o,--output", run.output, "results folder (default: <deck>-results next to the deck)");
  run_cmd->add_flag("-f,--force", run.force,
                    "replace a previous run's results: removes the files freeflight wrote in the results "
                    "folder (listed in its freeflight-run.txt), no others");
  run_cmd->add_option("--restart", run.restart, "continue from this checkpoint file");
  run_cmd->add_flag("-q,--quiet", run.quiet, "print only errors");
  int threads = 0;  // 0: flow::default_thread_count()
  run_cmd->add_option("--threads", threads, "OpenMP threads per rank (default 1, or OMP_NUM_THREADS)")
      ->check(CLI::Range(1, 1024));

  std::filesystem::path check_deck;
  bool check_quiet = false;
  CLI::App* check_cmd =
      app.add_subcommand("check", "validate a case deck and print its summary; writes nothing");
  check_cmd->add_option("case", check_deck, "the case deck (.toml)")->required();
  check_cmd->add_flag("-q,--quiet", check_quiet, "print only errors");

  GridOptions grid;
  CLI::App* grid_cmd = app.add_subcommand(
      "grid",
      "write a flow case's grids without solving: Plot3D, CGNS and VTK, their cell quality and a deck "
      "fragment that reads them back; for an overset case also the assembly at t = 0 (iblank) to VTK");
  grid_cmd->add_option("case", grid.deck, "the case deck (.toml)")->required();
  grid_cmd->add_option("-o,--output", grid.output,
                       "results folder (default: <deck>-results next to the deck)");
  grid_cmd->add_flag("-f,--force", grid.force,
                     "replace a previous run's results: removes the files freeflight wrote in the results "
                     "folder (listed in its freeflight-run.txt), no others");
  grid_cmd->add_flag("-q,--quiet", grid.quiet, "print only errors");

  PlotOptions plot;
  CLI::App* plot_cmd = app.add_subcommand(
      "plot",
      "draw PNG plots of a run's telemetry and residuals; of a free flight also its motion, loads, fins, "
      "Mach history and Mach cuts through the store");
  plot_cmd->add_option("run_dir", plot.run_dir, "a results folder written by freeflight run")->required();
  plot_cmd
      ->add_option(
          "--at", plot.at,
          "free flight: flight times (s) of Mach cut pictures besides the last snapshot's (the nearest "
          "snapshot each), comma-separated")
      ->delimiter(',');
  plot_cmd->add_flag("-q,--quiet", plot.quiet, "print only errors");

  CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare",
      "tabulate and plot the differences of two free-flight runs (B interpolated onto A's flight times): CG "
      "displacement, velocities, attitude, rates, hinge angles");
  compare_cmd->add_option("run_a", compare.run_a, "the reference free-flight results folder")->required();
  compare_cmd->add_option("run_b", compare.run_b, "the free-flight results folder compared with it")
      ->required();
  compare_cmd->add_option("-o,--output", compare.output,
                          "where the tables and plots go (default: <run_b>/compare-<name of run_a>)");
  compare_cmd->add_flag("-q,--quiet", compare.quiet, "print only errors");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the usage error
    return code == 0 ? 0 : static_cast<int>(ExitCode::bad_input);
  }

  if (quiet || run.quiet || check_quiet || plot.quiet || grid.quiet || compare.quiet)
    log::settings().level = log::Level::quiet;
  run.quiet = run.quiet || quiet;
  // A serial process that will run threads executes itself for passive waiting now, before any thread
  // and before MPI (passive_waiting.hpp; under a launcher main did, and MPI is running).
  if (!parallel::initialized() && ((*run_cmd && deck_may_run_threads(run.deck)) || *grid_cmd))
    flow::restart_with_passive_waiting(argv);
  if (*run_cmd) {
    flow::use_threads(threads > 0 ? threads : flow::default_thread_count());
    return run_command(run);
  }
  if (*check_cmd) return check_command(check_deck, check_quiet || quiet);
  if (*grid_cmd) {
    grid.quiet = grid.quiet || quiet;
    return grid_command(grid);
  }
  if (*compare_cmd) {
    compare.quiet = compare.quiet || quiet;
    return compare_command(compare);
  }
  plot.quiet = plot.quiet || quiet;
  return plot_command(plot);
}

}  // namespace

namespace {

std::string exit_meaning(int code) {
  switch (code) {
    case 0:
      return "success";
    case 2:
      return "bad input";
    case 3:
      return "run failed";
    case 130:
      return "interrupted (SIGINT)";
    case 143:
      return "terminated (SIGTERM)";
    default:
      return "failure";
  }
}

// The subcommand, with every failure turned into a plain message and an exit code: nothing reaches the
// user as "internal error" that is the file system's or the memory's doing.
int run_reporting_failures(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const InputError& e) {
    log::warn("error: {}", e.what());
    return static_cast<int>(ExitCode::bad_input);
  } catch (const RunError& e) {
    log::warn("run failed: {}", e.what());
    return static_cast<int>(ExitCode::run_failed);
  } catch (const std::filesystem::filesystem_error& e) {
    log::warn("run failed: {}: {}", e.path1().string(), e.code().message());
    return static_cast<int>(ExitCode::run_failed);
  } catch (const std::bad_alloc&) {
    log::warn("run failed: out of memory");
    return static_cast<int>(ExitCode::run_failed);
  } catch (const std::exception& e) {
    // A file system error from another rank arrives as its message (parallel/collective_error.hpp).
    constexpr std::string_view fs_prefix = "filesystem error: ";
    const std::string_view what = e.what();
    if (what.substr(0, fs_prefix.size()) == fs_prefix) {
      log::warn("run failed: {}", what.substr(fs_prefix.size()));
      return static_cast<int>(ExitCode::run_failed);
    }
    log::warn("run failed (internal error): {}", e.what());
    return static_cast<int>(ExitCode::run_failed);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Before anything that may use the build's vector instructions: a CPU without them would die of
  // SIGILL mid-run instead.
  const cpu::FeatureList missing = cpu::missing_features();
  if (missing.count > 0) {
    std::fputs("freeflight: this CPU lacks", stderr);
    for (int i = 0; i < missing.count; ++i) std::fprintf(stderr, " %s", missing.names[i]);
    std::fprintf(stderr,
                 ", which this build uses (FREEFLIGHT_ARCH=%s); rebuild on this machine, or for an older "
                 "instruction set everywhere: cmake --preset release -DFREEFLIGHT_ARCH=x86-64-v2\n",
                 cpu::build_arch());
    return static_cast<int>(ExitCode::failure);
  }
  // Under a launcher MPI starts at once, so a run or `grid` executes itself before (passive_waiting.hpp);
  // a serial one does so in dispatch, once it knows whether its deck needs threads.
  if (parallel::started_by_launcher() && subcommand_may_run_threads(argc, argv))
    flow::restart_with_passive_waiting(argv);
  // MPI starts here only under a launcher; a flow run starts it when it knows it is one (run_command).
  parallel::MpiSession mpi(argc, argv);
  const int code = run_reporting_failures(argc, argv);
  // The run log (when a run opened one) ends with how the program ended.
  log::run_log_line(fmt::format("exit status {} ({})", code, exit_meaning(code)));
  log::close_run_log();
  // For the tests of start-up (tests/app/cli_mpi_start.cmake): whether this process started MPI, and
  // whether it executed itself for passive waiting (which sets OMP_WAIT_POLICY).
  if (std::getenv("FREEFLIGHT_REPORT_MPI") != nullptr) {
    const char* wait = std::getenv("OMP_WAIT_POLICY");
    std::fprintf(stderr, "freeflight: MPI %s, OMP_WAIT_POLICY %s\n",
                 parallel::initialized() ? "started" : "not started", wait ? wait : "unset");
  }
  return code;
}

}  // namespace freeflight::app
