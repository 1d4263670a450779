#include "app/passive_waiting.hpp"

#include <toml++/toml.h>

#include <string_view>

namespace freeflight::app {

bool subcommand_may_run_threads(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (!a.empty() && a[0] == '-') continue;
    return a == "run" || a == "grid";
  }
  return false;
}

bool deck_may_run_threads(const std::filesystem::path& deck) {
  try {
    const toml::table t = toml::parse_file(deck.string());
    return t["case"]["type"].value_or(std::string_view{}) != "trajectory";
  } catch (const std::exception&) {
    return true;  // load_case reports what is wrong with it
  }
}

}  // namespace freeflight::app
