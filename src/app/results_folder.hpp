#pragma once
// Where a run writes, and the rules that protect a user's files (DESIGN.md "Users' data"):
//  - a run never writes into a folder holding anything unless told to: `--force` to replace an earlier
//    run's results, `--restart` to continue one;
//  - `--force` removes only the files freeflight wrote there (listed in its marker, app/results_marker.hpp),
//    leaves every other file in place (and says so), and refuses when an input of the run lies inside;
//  - nothing is created or cleared before the run's first file: every input error comes first;
//  - a run never overwrites a file it did not write.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "app/results_marker.hpp"

namespace freeflight::app {

// The default: "<deck folder>/<deck name>-results".
std::filesystem::path default_output_dir(const std::filesystem::path& deck);

// How a run uses its folder: a fresh run (the folder must be new or empty), --force (an earlier run's
// results are replaced), --restart (an earlier run is continued; a new folder is fine too).
enum class FolderUse { fresh, replace, restart };

// The run log's name in a results folder.
inline constexpr const char* run_log_name = "run.log";

class ResultsFolder {
 public:
  // Checks, touching nothing, that `dir` may take this run's results; InputError otherwise. `inputs`:
  // every file the run reads (the deck, its includes, grid and table files).
  ResultsFolder(std::filesystem::path dir, FolderUse use, std::filesystem::path deck,
                const std::vector<std::filesystem::path>& inputs);

  const std::filesystem::path& dir() const { return m_dir; }
  bool is_open() const { return m_open; }

  // Records `file` (a path inside dir) as written by freeflight, before it is created. The first call
  // opens the folder (below). Throws RunError for a path outside the folder and for an existing file
  // that freeflight did not write (it is never overwritten). Rank 0 only.
  void record(const std::filesystem::path& file);
  // Makes the folder ready, once: creates it, or with FolderUse::replace removes the files the earlier
  // run's marker lists; then writes the marker, the copy of the deck (case.toml, not on a restart) and
  // opens the run log (core/log.hpp). Rank 0 only.
  void open();

 private:
  std::filesystem::path relative_inside(const std::filesystem::path& file) const;
  void add(const std::filesystem::path& relative);
  void clear_earlier_run();

  std::filesystem::path m_dir;
  FolderUse m_use;
  std::filesystem::path m_deck;
  bool m_open = false;
  MarkerEntries m_earlier;  // the marker found by the check (replace, restart)
  std::set<std::string> m_files, m_folders;
  MarkerWriter m_marker;
};

// After the run: files (and the folders holding them) that a helper program wrote into results folder
// `dir` (the plot script) are added to its marker, so that `--force` removes them too. Nothing happens
// for a folder without freeflight's marker.
void adopt_into_marker(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& folders,
                       const std::vector<std::filesystem::path>& files);

}  // namespace freeflight::app
