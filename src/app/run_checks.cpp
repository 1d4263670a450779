#include "app/run_checks.hpp"

#include <fmt/format.h>

#include <optional>

#include "core/error.hpp"
#include "coupling/flow_grids.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/free_flight.hpp"
#include "coupling/overset_setup.hpp"
#include "coupling/trajectory_run.hpp"
#include "grid/metrics.hpp"

namespace freeflight::app {

namespace fs = std::filesystem;

void check_grids(const deck::Case& c) {
  if (!c.flow) return;  // a trajectory case has no grids
  const coupling::FlowConfig& cfg = *c.flow;
  // Every grid at once (vertices only), each grid file read once; then one block's metrics at a time.
  std::vector<grid::StructuredBlock> grids;
  std::optional<coupling::RunPieces> pieces;
  try {
    // An overset case also needs the run's pieces and interfaces (for its superblocks).
    if (cfg.overset.enabled) {
      pieces = coupling::run_pieces(cfg);
      grids = pieces->grids;
    } else {
      grids = coupling::make_grids(cfg);
    }
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", c.deck_file.string(), e.what()));
  }
  for (std::size_t b = 0; b < grids.size(); ++b) {
    try {
      grid::validate_geometry(grids[b]);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: [[block]] {}: {}", c.deck_file.string(), b + 1, e.what()));
    }
  }
  // Every body surface must close and every closing surface be read, before a folder is made (the
  // assembler's own checks, without its donor trees).
  if (pieces) {
    try {
      coupling::check_overset_bodies(cfg, *pieces);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", c.deck_file.string(), e.what()));
    }
  }
}

coupling::RestartCheck check_restart_checkpoint(const deck::Case& c, const fs::path& file) {
  std::string kind, expected;
  switch (c.type) {
    case deck::CaseType::flow:
      kind = "flow";
      expected = fmt::format("the {}.checkpoint of a flow run", c.flow->output.stem);
      break;
    case deck::CaseType::trajectory:
      kind = "trajectory";
      expected = "the checkpoint.bin of a trajectory run";
      break;
    case deck::CaseType::free_flight:
      kind = "free-flight";
      expected = fmt::format("the {}.checkpoint of a free-flight run", c.flow->output.stem);
      break;
  }
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) throw InputError(fmt::format("{}: no such checkpoint", file.string()));
  if (!fs::is_regular_file(st))
    throw InputError(fmt::format("{}: is {}, expected a checkpoint file ({})", file.string(),
                                 fs::is_directory(st) ? "a folder" : "not a plain file", expected));
  try {
    switch (c.type) {
      case deck::CaseType::flow:
        return coupling::check_flow_restart(*c.flow, file);
      case deck::CaseType::trajectory:
        return coupling::check_trajectory_restart(*c.trajectory, file);
      case deck::CaseType::free_flight:
        return coupling::check_free_flight_restart(*c.free_flight, file);
    }
  } catch (const InputError& e) {
    throw InputError(fmt::format("{} (this {} case continues from {})", e.what(), kind, expected));
  }
  throw InputError(fmt::format("{}: unknown case type", c.deck_file.string()));  // not reached
}

}  // namespace freeflight::app
