// `freeflight compare RUN_A RUN_B`: the folders checked here (so that a wrong one fails before anything is
// written), the tables and plots made by scripts/freeflight_compare.py, and what it wrote recorded in
// RUN_B's marker, as `freeflight plot` records its pages.

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/helper_script.hpp"
#include "app/results_folder.hpp"
#include "app/results_marker.hpp"
#include "core/error.hpp"

#ifndef FREEFLIGHT_COMPARE_SCRIPT
#define FREEFLIGHT_COMPARE_SCRIPT ""
#endif

namespace freeflight::app {

namespace fs = std::filesystem;

namespace {

// The bodies of a free-flight results folder: one motion_<body>.csv each (coupling/free_flight.hpp
// motion_history_file). Throws InputError for a folder that is missing or holds none.
std::set<std::string> motion_bodies(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(fmt::format("{}: no such results folder", dir.string()));
  std::set<std::string> bodies;
  for (const fs::path& f : files_in(dir)) {
    const std::string name = f.filename().string();
    constexpr std::string_view prefix = "motion_", suffix = ".csv";
    if (name.size() > prefix.size() + suffix.size() && name.starts_with(prefix) && name.ends_with(suffix))
      bodies.insert(name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()));
  }
  if (bodies.empty())
    throw InputError(
        fmt::format("{}: not a free-flight results folder (it holds no motion_<body>.csv)", dir.string()));
  return bodies;
}

std::string listed(const std::set<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The folder's own name, also for "." and a path ending in '/'.
std::string folder_name(const fs::path& dir) {
  const fs::path p = fs::weakly_canonical(fs::absolute(dir));
  return p.has_filename() ? p.filename().string() : p.parent_path().filename().string();
}

// A compare_* file already in `out` may be replaced only when RUN_B's marker lists it (an earlier
// compare wrote it): freeflight never overwrites a file it did not write.
void check_output(const fs::path& out, const fs::path& run_b) {
  if (!fs::exists(out)) return;
  if (!fs::is_directory(out)) throw InputError(fmt::format("--output {}: not a folder", out.string()));
  std::set<std::string> known;
  if (const std::optional<MarkerEntries> m = read_marker(run_b))
    for (const fs::path& f : m->files) known.insert(f.generic_string());
  for (const fs::path& f : files_in(out)) {
    if (!f.filename().string().starts_with("compare_")) continue;
    const fs::path rel = f.lexically_normal().lexically_relative(run_b.lexically_normal());
    if (!stays_inside(rel) || !known.count(rel.generic_string()))
      throw InputError(
          fmt::format("{} is in the way and freeflight did not write it (it is not listed in {}'s "
                      "{}): move it or choose another --output",
                      f.string(), run_b.string(), results_marker));
  }
}

}  // namespace

int compare_command(const CompareOptions& o) {
  const std::set<std::string> a = motion_bodies(o.run_a), b = motion_bodies(o.run_b);
  std::vector<std::string> shared;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(shared));
  if (shared.empty())
    throw InputError(fmt::format("{} and {} share no body ({}: {}; {}: {})", o.run_a.string(),
                                 o.run_b.string(), o.run_a.string(), listed(a), o.run_b.string(), listed(b)));
  const fs::path out = o.output.empty() ? o.run_b / ("compare-" + folder_name(o.run_a)) : o.output;
  // Absolute paths, so that an --output given one way and RUN_B another still compare as inside or not.
  const fs::path run_b_abs = fs::absolute(o.run_b), out_abs = fs::absolute(out);
  check_output(out_abs, run_b_abs);
  // The compare script ships in the source tree; FREEFLIGHT_COMPARE_SCRIPT in the environment overrides it.
  const fs::path script = helper_script("FREEFLIGHT_COMPARE_SCRIPT", FREEFLIGHT_COMPARE_SCRIPT);
  const bool out_existed = fs::exists(out);
  const std::set<fs::path> before = files_in(out_abs);
  std::vector<std::string> args = {o.run_a.string(), o.run_b.string(), "--output", out.string()};
  if (o.quiet) args.push_back("--quiet");
  const int code = run_helper_script(script, args);
  if (code == 2) return static_cast<int>(ExitCode::bad_input);
  if (code != 0) throw RunError(fmt::format("the compare script failed (exit {})", code));
  // Recorded in RUN_B's marker when the output lies inside RUN_B (adopt_into_marker skips other paths).
  std::vector<fs::path> made;
  for (const fs::path& f : files_in(out_abs))
    if (!before.count(f)) made.push_back(f);
  adopt_into_marker(run_b_abs, out_existed ? std::vector<fs::path>{} : std::vector{out_abs}, made);
  return static_cast<int>(ExitCode::success);
}

}  // namespace freeflight::app
