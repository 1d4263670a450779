// `freeflight grid DECK`: a flow deck's grids without solving (issues 9 and 10): every deck's grids in grid
// units as Plot3D, CGNS and VTK with their cell quality and a deck fragment that reads them back
// (app/grid_files.hpp); for an overset deck also the assembly at t = 0 written for ParaView, with the
// grids, pieces and interfaces of the run (coupling/flow_run.cpp's distribute_flow_blocks), on one process.

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/grid_files.hpp"
#include "app/results_folder.hpp"
#include "app/run_checks.hpp"
#include "case/case.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "coupling/frame_motion.hpp"
#include "coupling/overset_output.hpp"
#include "coupling/overset_setup.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::app {

namespace fs = std::filesystem;

namespace {

// Every piece's pose in C at t = 0: its deck block's body, or fixed in C.
std::vector<RigidTransform> poses_at_start(const coupling::FlowConfig& cfg, const coupling::RunPieces& c) {
  std::vector<RigidTransform> poses(c.pieces.size());
  if (cfg.bodies.empty()) return poses;
  const coupling::FrameState fs = coupling::frame_state(cfg.frame, cfg.bodies, 0.0);
  const std::vector<int> body = coupling::body_of_blocks(cfg.bodies, c.grids.size());
  for (std::size_t p = 0; p < c.pieces.size(); ++p) {
    const int b = body[std::size_t(c.pieces[p].parent)];
    if (b >= 0) poses[p] = fs.in_c[std::size_t(b)].pose;
  }
  return poses;
}

struct GridCounts {
  std::int64_t cells = 0, holes = 0, receivers = 0, orphans = 0, partial = 0;
};

std::vector<GridCounts> count_cells(const std::vector<overset::OversetGrid>& grids,
                                    const overset::Assembly& a) {
  std::vector<GridCounts> n(grids.size());
  for (std::size_t g = 0; g < grids.size(); ++g) {
    n[g].cells = grids[g].block0.cell_count();
    for_each_index(grids[g].block0.cell_box(), [&](int i, int j, int k) {
      if (a.iblank[g](i, j, k) == grid::iblank_hole) ++n[g].holes;
    });
  }
  for (const overset::Receiver& r : a.receivers) {
    ++n[std::size_t(r.grid)].receivers;
    if (r.orphan) ++n[std::size_t(r.grid)].orphans;
    if (!r.orphan && r.partial_stencil) ++n[std::size_t(r.grid)].partial;
  }
  return n;
}

std::string summary(const std::vector<overset::OversetGrid>& grids, const std::vector<GridCounts>& n,
                    const overset::AssemblyTimes& t, double setup_seconds) {
  std::string s = fmt::format("{:<24} {:>10} {:>10} {:>10} {:>8} {:>8}\n", "grid", "cells", "holes",
                              "receivers", "orphans", "partial");
  GridCounts all;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    s += fmt::format("{:<24} {:>10} {:>10} {:>10} {:>8} {:>8}\n", grids[g].name, n[g].cells, n[g].holes,
                     n[g].receivers, n[g].orphans, n[g].partial);
    all.cells += n[g].cells;
    all.holes += n[g].holes;
    all.receivers += n[g].receivers;
    all.orphans += n[g].orphans;
    all.partial += n[g].partial;
  }
  s += fmt::format("{:<24} {:>10} {:>10} {:>10} {:>8} {:>8}\n", "total", all.cells, all.holes, all.receivers,
                   all.orphans, all.partial);
  s += "(partial: receivers whose donor stencil had hole members, dropped with the weights renormalised)\n";
  s += fmt::format(
      "assembly (ms): setup {:.3f}; boxes {:.3f}, hole cut {:.3f}, overlap {:.3f}, fringes {:.3f}, donor "
      "search "
      "{:.3f} ({} searches)",
      1e3 * setup_seconds, 1e3 * t.boxes, 1e3 * t.hole_cut, 1e3 * t.overlap, 1e3 * t.fringes,
      1e3 * t.donor_search, t.donor_searches);
  return s;
}

// The overset assembly at t = 0 and what it took.
struct OversetAssembly {
  coupling::RunPieces pieces;
  std::optional<overset::Assembler> assembler;
  std::vector<RigidTransform> poses;
  const overset::Assembly* result = nullptr;
  double setup_seconds = 0.0;
};

void assemble(const coupling::FlowConfig& cfg, OversetAssembly& a) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  a.pieces = coupling::run_pieces(cfg);
  a.assembler.emplace(coupling::make_overset_assembler(cfg, a.pieces.grids, a.pieces.pieces,
                                                       a.pieces.interfaces, a.pieces.names));
  a.setup_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  a.poses = poses_at_start(cfg, a.pieces);
  a.result = &a.assembler->assemble(a.poses);
}

}  // namespace

int grid_command(const GridOptions& o) {
  // One process writes every grid (as every rank of a run assembles them); several would write the same
  // files.
  if (parallel::size() > 1)
    throw InputError(fmt::format("`freeflight grid` runs on one process, not {} (start it without mpirun)",
                                 parallel::size()));
  // As for a run: the deck and every grid (its geometry and [grid_quality]) are checked before the results
  // folder is touched.
  const deck::Case c = deck::load_case(o.deck);
  // A flow case's grids, or a free flight's (its flow part).
  if (!c.flow)
    throw InputError(fmt::format(
        "{}: `freeflight grid` writes a flow case's grids; a trajectory case has none", o.deck.string()));
  const coupling::FlowConfig& cfg = *c.flow;
  check_grids(c);
  const fs::path out = o.output.empty() ? default_output_dir(o.deck) : o.output;
  // Checked now, touching nothing: a folder that cannot take the results stops before any grid is made.
  ResultsFolder folder(out, o.force ? FolderUse::replace : FolderUse::fresh, o.deck, c.input_files);

  const DeckGrids grids = deck_grids(c);
  OversetAssembly overset;
  if (cfg.overset.enabled) assemble(cfg, overset);

  log::start_run_log();
  const auto record = [&](const fs::path& f) { folder.record(f); };
  std::vector<fs::path> files = write_grid_files(out, c, grids, record);
  std::vector<fs::path> assembly_files;
  if (overset.result)
    assembly_files = coupling::write_assembly_vtk(out, "assembly", overset.assembler->grids(), overset.poses,
                                                  *overset.result, record);
  folder.open();

  if (!o.quiet) {
    log::info("{}", deck::summarize(c));
    log::info("{}", quality_report(c, grids));
    if (overset.result)
      log::info("{}",
                summary(overset.assembler->grids(), count_cells(overset.assembler->grids(), *overset.result),
                        overset.assembler->times(), overset.setup_seconds));
    for (const fs::path& f : files) log::info("wrote {}", f.string());
    for (const fs::path& f : assembly_files) log::info("wrote {}", f.string());
  }
  if (overset.result && overset.result->stats.orphans > cfg.overset.max_orphans) {
    log::warn("{} orphan(s), more than max_orphans = {}: see {}", overset.result->stats.orphans,
              cfg.overset.max_orphans, assembly_files.back().string());
    return static_cast<int>(ExitCode::run_failed);
  }
  return static_cast<int>(ExitCode::success);
}

}  // namespace freeflight::app
