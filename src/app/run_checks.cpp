#include "app/run_checks.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "coupling/flow_checkpoint.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/trajectory_checkpoint.hpp"
#include "coupling/trajectory_run.hpp"
#include "grid/metrics.hpp"

namespace freeflight::app {

namespace fs = std::filesystem;

void check_grids(const deck::Case& c) {
  if (c.type != deck::CaseType::flow) return;
  const coupling::FlowConfig& cfg = *c.flow;
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    try {
      // One block at a time: only the largest block's grid and metrics are held at once.
      const grid::StructuredBlock g = coupling::make_grid(cfg.blocks[b], b);
      grid::validate_geometry(g, grid::compute_metrics(g));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: [[block]] {}: {}", c.deck_file.string(), b + 1, e.what()));
    }
  }
}

void check_restart_checkpoint(const deck::Case& c, const fs::path& file) {
  const bool flow = c.type == deck::CaseType::flow;
  const std::string expected = flow ? fmt::format("the {}.checkpoint of a flow run", c.flow->output.stem)
                                    : "the checkpoint.bin of a trajectory run";
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) throw InputError(fmt::format("{}: no such checkpoint", file.string()));
  if (!fs::is_regular_file(st))
    throw InputError(fmt::format("{}: is {}, expected a checkpoint file ({})", file.string(),
                                 fs::is_directory(st) ? "a folder" : "not a plain file", expected));
  try {
    if (flow) {
      // The header and the block count; each block's data is read (and its size checked) by the run.
      const coupling::FlowCheckpoint cp =
          coupling::read_flow_checkpoint(file, [](std::size_t) { return false; });
      if (cp.q.size() != c.flow->blocks.size())
        throw InputError(fmt::format("{}: holds {} block(s), the case has {}", file.string(), cp.q.size(),
                                     c.flow->blocks.size()));
    } else {
      const coupling::TrajectoryCheckpoint cp = coupling::read_trajectory_checkpoint(file);
      if (cp.bodies.size() != c.trajectory->bodies.size())
        throw InputError(fmt::format("{}: holds {} body(ies), the case has {}", file.string(),
                                     cp.bodies.size(), c.trajectory->bodies.size()));
    }
  } catch (const InputError& e) {
    throw InputError(
        fmt::format("{} (this {} case continues from {})", e.what(), flow ? "flow" : "trajectory", expected));
  }
}

}  // namespace freeflight::app
