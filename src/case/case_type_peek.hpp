#pragma once
// The case type a deck names, read without loading the case: for decisions a program takes before it
// loads the deck (whether it will run threads, app/passive_waiting.hpp). No includes are followed and
// nothing is checked; load_case reports what is wrong with a deck.

#include <filesystem>
#include <optional>

#include "case/case.hpp"

namespace freeflight::deck {

// [case] type of the deck's own text; nothing where the file cannot be read or parsed, or names no
// known type there (it may sit in an include).
std::optional<CaseType> peek_case_type(const std::filesystem::path& deck);

}  // namespace freeflight::deck
