#pragma once
// The subcommands of `freeflight`; each returns the process exit code (core/error.hpp ExitCode).

#include <filesystem>
#include <string>
#include <vector>

namespace freeflight::app {

struct RunOptions {
  std::filesystem::path deck;
  std::filesystem::path output;  // empty: next to the deck
  std::filesystem::path restart;
  bool force = false;
  bool quiet = false;
};

// `freeflight grid`: a flow deck's grids, their quality and, for an overset deck, the assembly at t = 0,
// written for inspection (no flow solve; app/grid_files.hpp).
struct GridOptions {
  std::filesystem::path deck;
  std::filesystem::path output;  // empty: next to the deck
  bool force = false;
  bool quiet = false;
};

int run_command(const RunOptions& o);
// Exit 0, 2 for bad input (a trajectory deck included), 3 when the orphans of an overset deck exceed its
// max_orphans (the files are written all the same).
int grid_command(const GridOptions& o);
int check_command(const std::filesystem::path& deck, bool quiet);

// `freeflight plot`: PNG pages of a results folder (scripts/freeflight_plot.py) into <run_dir>/plots.
struct PlotOptions {
  std::filesystem::path run_dir;
  std::vector<double> at;  // flight times (s) of extra Mach-cut pictures of a free flight
  bool quiet = false;
};
int plot_command(const PlotOptions& o);

// `freeflight compare`: two free-flight runs' motion histories tabulated and plotted against each other
// (scripts/freeflight_compare.py), B interpolated onto A's times. Exit 2 when a folder is not a free-flight
// results folder, when they share no body or no flight time, or when the output folder holds a compare_*
// file that freeflight did not write.
struct CompareOptions {
  std::filesystem::path run_a, run_b;
  std::filesystem::path output;  // empty: <run_b>/compare-<name of run_a>
  bool quiet = false;
};
int compare_command(const CompareOptions& o);

}  // namespace freeflight::app
