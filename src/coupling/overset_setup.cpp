#include "coupling/overset_setup.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "core/error.hpp"
#include "coupling/flow_connectivity.hpp"
#include "coupling/flow_grids.hpp"
#include "grid/plot3d.hpp"
#include "overset/tri_surface.hpp"

namespace freeflight::coupling {

namespace {

// One Plot3D block as a sheet: exactly one direction with a single vertex; the other two, in order, are
// the sheet's (ni, nj), so the file's i-fastest order is the sheet's.
overset::TriSurface sheet_of(const grid::Plot3dGridBlock& b, double scale, const ClosingSurfaceConfig& c,
                             std::size_t n) {
  int flat = -1;
  for (int d = 0; d < 3; ++d)
    if (b.dims[std::size_t(d)] == 1) flat = flat < 0 ? d : 3;
  std::array<int, 2> sheet{0, 0};
  for (int d = 0, m = 0; d < 3 && flat >= 0 && flat < 3; ++d)
    if (d != flat) sheet[std::size_t(m++)] = b.dims[std::size_t(d)];
  if (flat < 0 || flat == 3 || sheet[0] < 2 || sheet[1] < 2)
    throw InputError(
        fmt::format("{}: closing surface ({}): block {} ({} x {} x {} vertices) is not a sheet of "
                    "one vertex layer along exactly one direction",
                    c.file.string(), c.origin, n + 1, b.dims[0], b.dims[1], b.dims[2]));
  std::vector<Vec3> points(b.x.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = Vec3{b.x[i], b.y[i], b.z[i]} * scale;
  return overset::sheet_surface(points, sheet[0], sheet[1]);
}

}  // namespace

std::vector<overset::ClosingSurface> read_closing_surfaces(const FlowConfig& cfg,
                                                           std::span<const grid::BlockPiece> pieces,
                                                           std::span<const int> superblock) {
  std::vector<overset::ClosingSurface> out;
  for (const ClosingSurfaceConfig& c : cfg.overset.closing_surfaces) {
    int sb = -1;
    for (std::size_t p = 0; p < pieces.size() && sb < 0; ++p)
      if (pieces[p].parent == c.block) sb = superblock[p];
    if (sb < 0)
      throw InputError(
          fmt::format("{}: closing surface: block {} of the deck does not exist", c.origin, c.block + 1));
    grid::Plot3dGrid file;
    try {
      file = grid::read_plot3d(c.file);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{} (closing surface, {})", e.what(), c.origin));
    }
    if (file.blocks.empty())
      throw InputError(
          fmt::format("{}: closing surface ({}): the file holds no block", c.file.string(), c.origin));
    overset::ClosingSurface cs;
    cs.superblock = sb;
    for (std::size_t n = 0; n < file.blocks.size(); ++n)
      overset::append(cs.surface, sheet_of(file.blocks[n], cfg.grid_scale, c, n));
    out.push_back(std::move(cs));
  }
  return out;
}

RunPieces run_pieces(const FlowConfig& cfg) {
  RunPieces c;
  std::vector<grid::BlockInterface> from_files;
  c.grids = make_grids(cfg, &from_files);
  const std::vector<grid::BlockInterface> joins = connect_blocks(cfg, c.grids, from_files);
  std::vector<std::array<int, 3>> parent_cells;
  for (const grid::StructuredBlock& g : c.grids) parent_cells.push_back(g.cells());
  c.pieces = grid::split_blocks(parent_cells, cfg.connectivity.max_piece_cells);
  c.interfaces = grid::piece_interfaces(c.pieces, parent_cells, joins);
  std::vector<int> pieces_of(c.grids.size(), 0), number(c.pieces.size(), 0);
  for (std::size_t p = 0; p < c.pieces.size(); ++p) number[p] = ++pieces_of[std::size_t(c.pieces[p].parent)];
  for (std::size_t p = 0; p < c.pieces.size(); ++p) {
    const std::size_t b = std::size_t(c.pieces[p].parent);
    c.names.push_back(pieces_of[b] == 1 ? c.grids[b].name()
                                        : fmt::format("{}/{}", c.grids[b].name(), number[p]));
  }
  return c;
}

namespace {

// What the Assembler is made of: every piece as an OversetGrid, the closing surfaces, the options.
struct AssemblerInput {
  std::vector<overset::OversetGrid> grids;
  std::vector<overset::ClosingSurface> closing;
  overset::AssemblyOptions options;
};

AssemblerInput assembler_input(const FlowConfig& cfg, std::span<const grid::StructuredBlock> grids,
                               std::span<const grid::BlockPiece> pieces,
                               std::span<const grid::BlockInterface> piece_interfaces,
                               std::span<const std::string> names) {
  AssemblerInput in;
  in.grids = make_overset_grids(cfg, grids, pieces, piece_interfaces, names);
  in.closing = read_closing_surfaces(cfg, pieces, superblocks_of(pieces.size(), piece_interfaces));
  in.options = cfg.overset.assembly;
  in.options.cap_open_surfaces = cfg.overset.cap_open_surfaces;  // the deck's key lives beside the options
  return in;
}

}  // namespace

overset::Assembler make_overset_assembler(const FlowConfig& cfg, std::span<const grid::StructuredBlock> grids,
                                          std::span<const grid::BlockPiece> pieces,
                                          std::span<const grid::BlockInterface> piece_interfaces,
                                          std::span<const std::string> names) {
  AssemblerInput in = assembler_input(cfg, grids, pieces, piece_interfaces, names);
  try {
    return overset::Assembler(std::move(in.grids), {piece_interfaces.begin(), piece_interfaces.end()},
                              std::move(in.closing), in.options);
  } catch (const std::invalid_argument& e) {
    // A body surface that cannot be closed is the deck's (or its grids') fault.
    throw InputError(e.what());
  }
}

void check_overset_bodies(const FlowConfig& cfg, const RunPieces& run) {
  const AssemblerInput in = assembler_input(cfg, run.grids, run.pieces, run.interfaces, run.names);
  try {
    overset::check_bodies(in.grids, in.closing, in.options);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

}  // namespace freeflight::coupling
