#pragma once
// What a run reads besides the deck, checked before anything is written (DESIGN.md "Users' data"): the
// grids (read or generated, their metrics valid) and the checkpoint a restart continues from. Each
// throws InputError naming the deck and block, or the checkpoint.

#include <filesystem>

#include "case/case.hpp"
#include "coupling/deck_fingerprint.hpp"

namespace freeflight::app {

// Every block's grid of a flow case, built and checked as the run will build it; nothing for a trajectory
// case (it has no grid).
void check_grids(const deck::Case& c);

// The checkpoint `file` exists and is a plain file; then the run's own check of it (coupling's
// check_flow_restart / check_trajectory_restart: kind, checksum, counters, blocks or bodies, the deck it
// came from), whose refusal also says what this case continues from. Collective.
coupling::RestartCheck check_restart_checkpoint(const deck::Case& c, const std::filesystem::path& file);

}  // namespace freeflight::app
