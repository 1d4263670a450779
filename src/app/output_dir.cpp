#include "app/output_dir.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>

#include "core/error.hpp"

namespace freeflight::app {

namespace fs = std::filesystem;

fs::path default_output_dir(const fs::path& deck) {
  return deck.parent_path() / (deck.stem().string() + "-results");
}

void check_output_dir(const fs::path& dir, bool force, bool restart) {
  if (!fs::exists(dir)) return;
  if (!fs::is_directory(dir)) throw InputError(fmt::format("{}: exists and is not a folder", dir.string()));
  if (fs::is_empty(dir)) return;
  const bool ours = fs::exists(dir / results_marker);
  if (restart) {
    if (!ours) throw InputError(fmt::format("{}: not a freeflight results folder to continue", dir.string()));
    return;
  }
  if (!force)
    throw InputError(
        fmt::format("{}: holds {}; use --force to replace them or --output DIR to write elsewhere",
                    dir.string(), ours ? "a previous run's results" : "other files"));
  if (!ours)
    throw InputError(fmt::format(
        "{}: is not empty and was not made by freeflight; refusing to clear it with --force", dir.string()));
}

void prepare_output_dir(const fs::path& dir, const fs::path& deck, bool force, bool restart) {
  if (fs::exists(dir) && force && !restart) fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream marker(dir / results_marker, std::ios::app);
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  marker << (restart ? "restarted " : "run ") << "of " << fs::absolute(deck).string() << " at "
         << std::ctime(&now);
  if (!restart) fs::copy_file(deck, dir / "case.toml", fs::copy_options::overwrite_existing);
}

}  // namespace freeflight::app
