#pragma once
// What the overset verification cases share (verify_overset.cpp): loading a deck of this folder and
// re-gridding it, running it quietly, reading the assembly's iblank off the final blocks, and the
// composite field of a background block with a finer Cartesian patch.

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "coupling/flow_run.hpp"
#include "flow/flow_block.hpp"

namespace freeflight::verification {

// The deck `name` of verification/overset, as the run takes it.
coupling::FlowConfig load_overset_deck(const std::string& name);

// Sets block b's cells (for an O-grid: of the whole O-grid) and makes its boundary regions whole faces
// again (every deck here gives whole faces).
void set_cells(coupling::FlowBlockConfig& b, std::array<int, 3> cells);

struct RunOptions {
  std::filesystem::path restart_from;  // empty: a fresh start
  bool keep_dir = false;               // do not clear the folder first (a restart writes into it)
  std::function<void(const coupling::ProgressInfo&)> progress;
};

// Runs `cfg` in <working dir>/overset_<tag> (the test's build folder; cleared first).
coupling::FlowResult run_case(const coupling::FlowConfig& cfg, const std::string& tag,
                              const RunOptions& options = {});
std::filesystem::path case_dir(const std::string& tag);

// The assembly's cell iblank as the run left it on the final blocks (grid::iblank_*).
inline int iblank_of(const flow::FlowBlock& fb, int i, int j, int k) { return fb.grid.iblank()(i, j, k); }

struct IblankCount {
  long active = 0, receivers = 0, holes = 0;
};
IblankCount count_iblank(const flow::FlowBlock& fb);

// Block `background` with every cell that does not solve (a receiver or a hole) given the state of
// block `patch` at its centroid, by trilinear interpolation between the patch's cell centres (the patch
// is an axis-aligned uniform box of `box`; points within half a cell of its faces take the nearest
// centres' plane). What the composite overset solution is on the background's cells.
flow::FlowBlock composite(const flow::FlowBlock& background, const flow::FlowBlock& patch,
                          const grid::BoxParams& box);

// Wall pressure coefficient of the j = 0 cells (k = 0) of the O-grid blocks `blocks`, by the angle of
// their centroid about `centre` in (-pi, pi]; cp from the relative Mach number `mach`.
std::map<double, double> wall_cp(const coupling::FlowResult& r, std::span<const std::size_t> blocks,
                                 double gamma, double mach, const Vec3& centre = {});
// cp at angle t by linear interpolation between the neighbouring entries, periodic in the angle.
double cp_at(const std::map<double, double>& cp, double t);
// The largest |a(t) - b(t)| over a's angles (b interpolated).
double max_cp_difference(const std::map<double, double>& a, const std::map<double, double>& b);
// The root mean square of a(t) - b(t) over a's angles.
double rms_cp_difference(const std::map<double, double>& a, const std::map<double, double>& b);

}  // namespace freeflight::verification
