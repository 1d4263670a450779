// `freeflight grid DECK`: the overset assembly of a case at t = 0, without solving, written for ParaView
// (issue 9). The grids, pieces and interfaces are those of the run (coupling/flow_run.cpp's
// distribute_flow_blocks), on one process.

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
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
  std::int64_t cells = 0, holes = 0, receivers = 0, orphans = 0;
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
  }
  return n;
}

std::string summary(const std::vector<overset::OversetGrid>& grids, const std::vector<GridCounts>& n,
                    const overset::AssemblyTimes& t, double setup_seconds) {
  std::string s =
      fmt::format("{:<24} {:>10} {:>10} {:>10} {:>8}\n", "grid", "cells", "holes", "receivers", "orphans");
  GridCounts all;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    s += fmt::format("{:<24} {:>10} {:>10} {:>10} {:>8}\n", grids[g].name, n[g].cells, n[g].holes,
                     n[g].receivers, n[g].orphans);
    all.cells += n[g].cells;
    all.holes += n[g].holes;
    all.receivers += n[g].receivers;
    all.orphans += n[g].orphans;
  }
  s += fmt::format("{:<24} {:>10} {:>10} {:>10} {:>8}\n", "total", all.cells, all.holes, all.receivers,
                   all.orphans);
  s += fmt::format(
      "assembly (ms): setup {:.3f}; boxes {:.3f}, hole cut {:.3f}, overlap {:.3f}, fringes {:.3f}, donor "
      "search "
      "{:.3f} ({} searches)",
      1e3 * setup_seconds, 1e3 * t.boxes, 1e3 * t.hole_cut, 1e3 * t.overlap, 1e3 * t.fringes,
      1e3 * t.donor_search, t.donor_searches);
  return s;
}

}  // namespace

int grid_command(const GridOptions& o) {
  // One process assembles every grid (as every rank of a run does); several would write the same files.
  if (parallel::size() > 1)
    throw InputError(fmt::format("`freeflight grid` runs on one process, not {} (start it without mpirun)",
                                 parallel::size()));
  // As for a run: the deck and every grid are checked before the results folder is touched.
  const deck::Case c = deck::load_case(o.deck);
  if (c.type != deck::CaseType::flow || !c.flow)
    throw InputError(fmt::format("{}: `freeflight grid` assembles overset grids; a trajectory case has none",
                                 o.deck.string()));
  const coupling::FlowConfig& cfg = *c.flow;
  if (!cfg.overset.enabled)
    throw InputError(
        fmt::format("{}: the case is not overset (no [overset] table): there is nothing to "
                    "assemble",
                    o.deck.string()));
  check_grids(c);
  const fs::path out = o.output.empty() ? default_output_dir(o.deck) : o.output;
  // Checked now, touching nothing: a folder that cannot take the results stops before the assembly.
  ResultsFolder folder(out, o.force ? FolderUse::replace : FolderUse::fresh, o.deck, c.input_files);

  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const coupling::RunPieces pieces = coupling::run_pieces(cfg);
  overset::Assembler assembler =
      coupling::make_overset_assembler(cfg, pieces.grids, pieces.pieces, pieces.interfaces, pieces.names);
  const double setup_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  const std::vector<RigidTransform> poses = poses_at_start(cfg, pieces);
  const overset::Assembly& a = assembler.assemble(poses);

  log::start_run_log();
  const std::vector<fs::path> files = coupling::write_assembly_vtk(
      out, "assembly", assembler.grids(), poses, a, [&](const fs::path& f) { folder.record(f); });
  folder.open();

  const std::vector<GridCounts> n = count_cells(assembler.grids(), a);
  if (!o.quiet) {
    log::info("{}", deck::summarize(c));
    log::info("{}", summary(assembler.grids(), n, assembler.times(), setup_seconds));
    for (const fs::path& f : files) log::info("wrote {}", f.string());
  }
  if (a.stats.orphans > cfg.overset.max_orphans) {
    log::warn("{} orphan(s), more than max_orphans = {}: see {}", a.stats.orphans, cfg.overset.max_orphans,
              files.back().string());
    return static_cast<int>(ExitCode::run_failed);
  }
  return static_cast<int>(ExitCode::success);
}

}  // namespace freeflight::app
