#include "app/passive_waiting.hpp"

#include <string_view>

#include "case/case_type_peek.hpp"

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
  return deck::peek_case_type(deck) != deck::CaseType::trajectory;
}

}  // namespace freeflight::app
