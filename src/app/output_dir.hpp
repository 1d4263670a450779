#pragma once
// Where a run writes, and the rule that protects earlier results: a run never writes into a folder
// holding a previous run's results unless told to with --force (which then clears that folder), and
// --force never deletes a folder that freeflight did not make.

#include <filesystem>

namespace freeflight::app {

// The default: "<deck folder>/<deck name>-results".
std::filesystem::path default_output_dir(const std::filesystem::path& deck);

// The marker file freeflight leaves in every results folder it makes.
inline constexpr const char* results_marker = "freeflight-run.txt";

// Checks that `dir` may be used (InputError otherwise), without touching anything. With `restart`,
// an existing results folder is continued, not cleared.
void check_output_dir(const std::filesystem::path& dir, bool force, bool restart);
// Creates (or, with force, clears and re-creates) the folder and writes the marker. Rank 0 only.
void prepare_output_dir(const std::filesystem::path& dir, const std::filesystem::path& deck, bool force,
                        bool restart);

}  // namespace freeflight::app
