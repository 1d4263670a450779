#pragma once
// The overset assembly of a flow case (DESIGN.md "Overset assembly"; issue 9): every piece of every deck
// block as an overset::OversetGrid (every rank holds all of them: any rank may search any donor), the
// hierarchy from the deck (superblocks from the block-to-block interfaces, dynamic groups from the
// bodies, super dynamic groups from [[body]] group, priorities), the closing surfaces read, and the
// Assembler built once.

#include <span>
#include <string>
#include <vector>

#include "coupling/flow_run.hpp"
#include "grid/block_interface.hpp"
#include "grid/block_split.hpp"
#include "grid/structured_block.hpp"
#include "overset/assembly.hpp"

namespace freeflight::coupling {

// The deck's grids (make_grids), the run's pieces of them, the pieces' interfaces and names: what
// distribute_flow_blocks (flow_run.cpp) makes on every rank, on one process (the `grid` command, the
// checks before a run).
struct RunPieces {
  std::vector<grid::StructuredBlock> grids;
  std::vector<grid::BlockPiece> pieces;
  std::vector<grid::BlockInterface> interfaces;
  std::vector<std::string> names;
};
RunPieces run_pieces(const FlowConfig& cfg);

// `grids`: the deck's blocks (make_grids), `pieces` and `piece_interfaces` as in FlowBlockSet, `names`
// the pieces' names. Each piece's reference geometry gets its true ghost vertices over the interfaces
// (a local, all-pieces vertex halo) and its metrics. Throws InputError (naming the deck block or the
// closing surface's file and deck line) for a closing surface that cannot be read or a body surface that
// cannot be closed.
overset::Assembler make_overset_assembler(const FlowConfig& cfg, std::span<const grid::StructuredBlock> grids,
                                          std::span<const grid::BlockPiece> pieces,
                                          std::span<const grid::BlockInterface> piece_interfaces,
                                          std::span<const std::string> names);

// The grids of make_overset_assembler without the Assembler: one OversetGrid per piece (reference
// geometry with true ghost vertices, metrics, wall / overlap / physical patches, superblock, body, group,
// priority), in piece order.
std::vector<overset::OversetGrid> make_overset_grids(const FlowConfig& cfg,
                                                     std::span<const grid::StructuredBlock> grids,
                                                     std::span<const grid::BlockPiece> pieces,
                                                     std::span<const grid::BlockInterface> piece_interfaces,
                                                     std::span<const std::string> names);

// The deck's closing surfaces, read (Plot3D sheets, scaled by cfg.grid_scale) and given the superblock of
// their deck block's first piece. Throws InputError naming the file and the deck line.
std::vector<overset::ClosingSurface> read_closing_surfaces(const FlowConfig& cfg,
                                                           std::span<const grid::BlockPiece> pieces,
                                                           std::span<const int> superblock);

// The assembler's checks of the hierarchy and of every body surface (overset::check_bodies), without
// building the donor trees: for the checks before a run. Throws InputError as make_overset_assembler.
void check_overset_bodies(const FlowConfig& cfg, const RunPieces& run);

// The superblock of every piece: pieces joined by block-to-block interfaces (union-find), numbered by
// their first piece.
std::vector<int> superblocks_of(std::size_t pieces, std::span<const grid::BlockInterface> piece_interfaces);

}  // namespace freeflight::coupling
