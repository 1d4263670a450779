#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <vector>

#include "app/commands.hpp"
#include "app/results_folder.hpp"
#include "core/error.hpp"
#include "core/log.hpp"

#ifndef FREEFLIGHT_PLOT_SCRIPT
#define FREEFLIGHT_PLOT_SCRIPT ""
#endif

namespace freeflight::app {

namespace {
// The plot script ships in the source tree (scripts/freeflight_plot.py); FREEFLIGHT_PLOT_SCRIPT in the
// environment overrides where it is looked for.
std::filesystem::path plot_script() {
  if (const char* env = std::getenv("FREEFLIGHT_PLOT_SCRIPT")) return env;
  return FREEFLIGHT_PLOT_SCRIPT;
}

std::set<std::filesystem::path> files_in(const std::filesystem::path& dir) {
  std::set<std::filesystem::path> files;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec))
    files.insert(it->path());
  return files;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += (ch == '\'') ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}
}  // namespace

int plot_command(const std::filesystem::path& run_dir, bool quiet) {
  if (!std::filesystem::is_directory(run_dir))
    throw InputError(fmt::format("{}: no such results folder", run_dir.string()));
  const std::filesystem::path script = plot_script();
  if (!std::filesystem::exists(script))
    throw RunError(fmt::format("plot script {} not found (set FREEFLIGHT_PLOT_SCRIPT)", script.string()));
  // Debian's python3 has matplotlib from python3-matplotlib; a python3 earlier in PATH may not.
  const char* python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  // What the script adds to plots/ goes into the results folder's marker: `run --force` removes it too.
  const std::filesystem::path plots = run_dir / "plots";
  const bool plots_existed = std::filesystem::exists(plots);
  const std::set<std::filesystem::path> before = files_in(plots);
  const std::string cmd = fmt::format("{} {} {}{}", python, shell_quote(script.string()),
                                      shell_quote(run_dir.string()), quiet ? " --quiet" : "");
  const int status = std::system(cmd.c_str());
  if (status == -1 || !WIFEXITED(status)) throw RunError("could not run the plot script");
  const int code = WEXITSTATUS(status);
  if (code == 2) return static_cast<int>(ExitCode::bad_input);
  if (code != 0) throw RunError(fmt::format("the plot script failed (exit {})", code));
  std::vector<std::filesystem::path> made;
  for (const std::filesystem::path& f : files_in(plots))
    if (!before.count(f)) made.push_back(f);
  adopt_into_marker(run_dir, plots_existed ? std::vector<std::filesystem::path>{} : std::vector{plots}, made);
  return static_cast<int>(ExitCode::success);
}

}  // namespace freeflight::app
