#include <fmt/format.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/helper_script.hpp"
#include "app/results_folder.hpp"
#include "core/error.hpp"

#ifndef FREEFLIGHT_PLOT_SCRIPT
#define FREEFLIGHT_PLOT_SCRIPT ""
#endif

namespace freeflight::app {

int plot_command(const PlotOptions& o) {
  if (!std::filesystem::is_directory(o.run_dir))
    throw InputError(fmt::format("{}: no such results folder", o.run_dir.string()));
  // The plot script ships in the source tree (scripts/freeflight_plot.py); FREEFLIGHT_PLOT_SCRIPT in the
  // environment overrides where it is looked for.
  const std::filesystem::path script = helper_script("FREEFLIGHT_PLOT_SCRIPT", FREEFLIGHT_PLOT_SCRIPT);
  // What the script adds to plots/ goes into the results folder's marker: `run --force` removes it too.
  const std::filesystem::path plots = o.run_dir / "plots";
  const bool plots_existed = std::filesystem::exists(plots);
  const std::set<std::filesystem::path> before = files_in(plots);
  std::vector<std::string> args = {o.run_dir.string()};
  if (!o.at.empty()) {
    std::string times;
    for (double t : o.at) times += fmt::format("{}{:.17g}", times.empty() ? "" : ",", t);
    args.insert(args.end(), {"--at", times});
  }
  if (o.quiet) args.push_back("--quiet");
  const int code = run_helper_script(script, args);
  if (code == 2) return static_cast<int>(ExitCode::bad_input);
  if (code != 0) throw RunError(fmt::format("the plot script failed (exit {})", code));
  std::vector<std::filesystem::path> made;
  for (const std::filesystem::path& f : files_in(plots))
    if (!before.count(f)) made.push_back(f);
  adopt_into_marker(o.run_dir, plots_existed ? std::vector<std::filesystem::path>{} : std::vector{plots},
                    made);
  return static_cast<int>(ExitCode::success);
}

}  // namespace freeflight::app
