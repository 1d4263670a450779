#pragma once
// What a checkpoint remembers of the deck that made it, so that a restart with another deck is refused
// naming what differs, and a restart with safe changes goes on and lists them. Each entry is one setting
// as text ("body.store.mass" = "900"); its role says whether a restart may change it:
//  - physics: never (free stream, gas, numerics, grids (as a hash of their coordinates), bodies, time step);
//  - output, stop: always (file settings, stop time or step count, stop conditions);
//  - schedule: only when it takes effect after the restart step (from_step > restart step).
// The fingerprint is the hash of the physics entries: equal fingerprints, same physics.

#include <cstdint>
#include <string>
#include <vector>

namespace freeflight::coupling {

enum class EntryRole : std::uint8_t { physics = 0, output = 1, stop = 2, schedule = 3 };

struct DeckEntry {
  std::string key;
  std::string value;
  EntryRole role = EntryRole::physics;
  std::int64_t from_step = 0;  // schedule entries: the first step they apply to
};

std::uint64_t physics_fingerprint(const std::vector<DeckEntry>& entries);

struct DeckChanges {
  std::vector<std::string> refused;  // "body.store.mass: 900 in the checkpoint, 400 in the deck"
  std::vector<std::string> allowed;
};
DeckChanges compare_decks(const std::vector<DeckEntry>& checkpoint, const std::vector<DeckEntry>& deck,
                          std::int64_t restart_step);

// Throws InputError "<file>: was written by a run of another deck: <refused>; ..." when a physics entry
// differs; returns the allowed changes (for the log).
std::vector<std::string> check_restart_deck(const std::string& file, const std::vector<DeckEntry>& checkpoint,
                                            const std::vector<DeckEntry>& deck, std::int64_t restart_step);

// What a restart from a checkpoint would do, learnt before anything is written (exit 2 writes nothing).
struct RestartCheck {
  bool finished = false;      // the run it holds is done under this deck: a restart does nothing
  std::int64_t step = 0;      // of the checkpoint
  std::string finished_note;  // e.g. "it stopped at the ground at step 812"
  std::vector<std::string> allowed_changes;
};

// Helpers for building entries.
std::string entry_value(double v);  // shortest text that reads back as the same double
std::uint64_t hash_doubles(const std::vector<double>& v);

}  // namespace freeflight::coupling
