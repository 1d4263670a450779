#include "coupling/deck_fingerprint.hpp"

#include <fmt/format.h>

#include <map>

#include "core/checksum.hpp"
#include "core/error.hpp"

namespace freeflight::coupling {

std::string entry_value(double v) { return fmt::format("{}", v); }

std::uint64_t hash_doubles(const std::vector<double>& v) {
  Fnv1a64 h;
  h.add(v.data(), v.size() * sizeof(double));
  return h.value();
}

std::uint64_t physics_fingerprint(const std::vector<DeckEntry>& entries) {
  Fnv1a64 h;
  for (const DeckEntry& e : entries) {
    if (e.role != EntryRole::physics) continue;
    h.add(e.key);
    h.add("=");
    h.add(e.value);
    h.add("\n");
  }
  return h.value();
}

DeckChanges compare_decks(const std::vector<DeckEntry>& checkpoint, const std::vector<DeckEntry>& deck,
                          std::int64_t restart_step) {
  std::map<std::string, std::pair<const DeckEntry*, const DeckEntry*>> both;  // sorted: stable messages
  for (const DeckEntry& e : checkpoint) both[e.key].first = &e;
  for (const DeckEntry& e : deck) both[e.key].second = &e;
  DeckChanges c;
  for (const auto& [key, p] : both) {
    const std::string was = p.first ? p.first->value : std::string("(none)");
    const std::string now = p.second ? p.second->value : std::string("(none)");
    if (was == now) continue;
    const DeckEntry& e = p.second ? *p.second : *p.first;
    bool safe = e.role == EntryRole::output || e.role == EntryRole::stop;
    if (e.role == EntryRole::schedule)
      safe = (!p.first || p.first->from_step > restart_step) &&
             (!p.second || p.second->from_step > restart_step);
    const std::string line = fmt::format("{}: {} in the checkpoint, {} in the deck", key, was, now);
    (safe ? c.allowed : c.refused).push_back(line);
  }
  return c;
}

std::vector<std::string> check_restart_deck(const std::string& file, const std::vector<DeckEntry>& checkpoint,
                                            const std::vector<DeckEntry>& deck, std::int64_t restart_step) {
  const DeckChanges c = compare_decks(checkpoint, deck, restart_step);
  if (!c.refused.empty()) {
    std::string list;
    for (const std::string& r : c.refused) list += "\n  " + r;
    throw InputError(fmt::format(
        "{}: was written by a run of another deck; refusing to restart from it. What differs:{}\n"
        "Only output settings, the stop time or steps, stop conditions and schedule entries after the "
        "restart step (step {}) may change in a restart.",
        file, list, restart_step));
  }
  return c.allowed;
}

}  // namespace freeflight::coupling
