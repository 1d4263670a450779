#pragma once
// What a run reads besides the deck, checked before anything is written (DESIGN.md "Users' data"): the
// grids (read or generated, their metrics valid) and the checkpoint a restart continues from. Each
// throws InputError naming the deck and block, or the checkpoint.

#include <filesystem>

#include "case/case.hpp"

namespace freeflight::app {

// Every block's grid of a flow case, built and checked as the run will build it; nothing for a trajectory
// case (it has no grid).
void check_grids(const deck::Case& c);

// The checkpoint `file` exists, is a file, is readable and is a checkpoint of this kind of case (flow or
// trajectory), with as many blocks or bodies as the case.
void check_restart_checkpoint(const deck::Case& c, const std::filesystem::path& file);

}  // namespace freeflight::app
