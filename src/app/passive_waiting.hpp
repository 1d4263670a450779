#pragma once
// When freeflight executes itself again so that idle OpenMP threads sleep (flow/thread_count.hpp): only
// for work that may run threads. The second start loads every library again, 20-40 ms of wall time on the
// development machine (bench/startup), a third of `--version` and of a short trajectory run, which need
// no threads. libgomp reads OMP_WAIT_POLICY before main, so the exec must come before any thread, and
// before MPI_Init (a started MPI process must not exec).

#include <filesystem>

namespace freeflight::app {

// Whether the command line's subcommand may run threads: `run` (its deck is read later) or `grid`.
// The subcommand is the first argument that is not an option: the program's own options (--quiet,
// --help, --version) take no values.
bool subcommand_may_run_threads(int argc, char** argv);

// Whether a run of this deck may run threads: every deck but one whose [case] type is "trajectory". A
// quick look at the deck's own text (no includes, no checks): a deck it cannot read, or whose type sits
// in an include, counts as a flow, which costs only the exec.
bool deck_may_run_threads(const std::filesystem::path& deck);

}  // namespace freeflight::app
