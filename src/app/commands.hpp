#pragma once
// The subcommands of `freeflight`; each returns the process exit code (core/error.hpp ExitCode).

#include <filesystem>
#include <string>

namespace freeflight::app {

struct RunOptions {
  std::filesystem::path deck;
  std::filesystem::path output;  // empty: next to the deck
  std::filesystem::path restart;
  bool force = false;
  bool quiet = false;
};

int run_command(const RunOptions& o);
int check_command(const std::filesystem::path& deck, bool quiet);
int plot_command(const std::filesystem::path& run_dir, bool quiet);

}  // namespace freeflight::app
