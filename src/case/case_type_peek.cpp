#include "case/case_type_peek.hpp"

#include <toml++/toml.h>

#include <exception>
#include <string_view>

namespace freeflight::deck {

std::optional<CaseType> peek_case_type(const std::filesystem::path& deck) {
  try {
    const toml::table t = toml::parse_file(deck.string());
    const std::optional<std::string_view> type = t["case"]["type"].value<std::string_view>();
    if (!type) return std::nullopt;
    for (const EnumName<CaseType>& e : case_type_names)
      if (e.name == *type) return e.value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace freeflight::deck
