#pragma once
// The deck's overset settings ([overset], issue 9; DESIGN.md "Overset assembly"), non-dimensional and
// validated by case/. A run is overset when the deck has an [overset] table: then every step (every
// step of a moving case, once for a fixed one) assembles the grids (overset/assembly.hpp).

#include <filesystem>
#include <string>
#include <vector>

#include "overset/assembly.hpp"

namespace freeflight::coupling {

// An explicit surface closing a superblock's body (deck [[overset.closing_surface]]): a Plot3D file of
// sheets (one block with a single vertex layer along one direction), in grid units, in the reference
// coordinates of `block`'s superblock.
struct ClosingSurfaceConfig {
  int block = 0;  // 0-based deck block; the surface belongs to the superblock holding it
  std::filesystem::path file;
  std::string origin;  // "deck.toml:42" for messages
};

struct OversetConfig {
  bool enabled = false;
  overset::AssemblyOptions assembly;
  bool cap_open_surfaces = true;  // close open wall surfaces by capping their boundary loops
  long max_orphans = 0;           // a step with more orphans stops the run (exit 3, with a checkpoint)
  std::vector<ClosingSurfaceConfig> closing_surfaces;
  // Per deck block (empty: all 0): a higher priority wins the overlap over a finer cell.
  std::vector<int> priority;
  // Per body (coupling's body index; empty: none): its super dynamic group, an index into group_names
  // (-1: the body is in no group).
  std::vector<int> body_group;
  std::vector<std::string> group_names;
};

}  // namespace freeflight::coupling
