#pragma once
// A flow-only run (issue 3): one or more structured blocks, prescribed grid motion, implicit time
// stepping, output, checkpoints. Everything comes in one plain struct, filled by case/flow_deck.cpp from
// the deck (or directly by tests); the run writes into RunContext::output_dir.

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/enum_names.hpp"
#include "core/index_box.hpp"
#include "core/reference_scales.hpp"
#include "core/vec3.hpp"
#include "coupling/deck_fingerprint.hpp"
#include "coupling/flow_block_set.hpp"
#include "coupling/flow_bodies.hpp"
#include "coupling/frame_motion.hpp"
#include "coupling/overset_config.hpp"
#include "coupling/run_context.hpp"
#include "coupling/run_loop.hpp"
#include "coupling/store_config.hpp"
#include "flow/boundary.hpp"
#include "flow/cfl_controller.hpp"
#include "flow/flow_block.hpp"
#include "flow/grid_motion.hpp"
#include "flow/solver.hpp"
#include "flow/surface_loads.hpp"
#include "flow/time_stepper.hpp"
#include "grid/generators.hpp"
#include "grid/grid_quality.hpp"
#include "parallel/block_distribution.hpp"

namespace freeflight::coupling {

struct FlowFreestream {
  double mach = 0.8;                    // of the air relative to the inertial frame
  double alpha = 0.0;                   // angle of attack, rad
  double beta = 0.0;                    // sideslip, rad
  double gamma = constants::gamma_air;  // the run's one gamma: fluxes, conditions, Jacobians, output
};

enum class BlockSource { box, ramp, wavy_box, plot3d, cgns, cylinder_ogrid, sphere, store };
inline constexpr EnumName<BlockSource> block_source_names[] = {
    {BlockSource::ramp, "ramp"},         {BlockSource::box, "box"},
    {BlockSource::wavy_box, "wavy_box"}, {BlockSource::plot3d, "plot3d"},
    {BlockSource::cgns, "cgns"},         {BlockSource::cylinder_ogrid, "cylinder_ogrid"},
    {BlockSource::sphere, "sphere"},     {BlockSource::store, "store"}};
constexpr std::span<const EnumName<BlockSource>> enum_names(BlockSource) { return block_source_names; }

struct FlowBlockConfig {
  BlockSource source = BlockSource::box;
  grid::BoxParams box;
  grid::RampParams ramp;
  grid::WavyBoxParams wavy;
  std::filesystem::path plot3d_file;
  int plot3d_block = 1;  // 1-based block of the file
  std::filesystem::path cgns_file;
  int cgns_zone = 1;                   // 1-based structured zone of the file's first base
  grid::CylinderOGridParams cylinder;  // one block of the O-grid: cylinder.block (0-based) of cylinder.blocks
  grid::SphereParams sphere;
  // source store: block store_block (0-based, in store_blocks order) of FlowConfig::stores[store]
  int store = -1;
  int store_block = -1;
  std::vector<flow::BoundaryRegion> boundaries;
  flow::GridMotion motion;
};

struct FlowTimeConfig {
  flow::Integrator integrator = flow::Integrator::steady;
  flow::StepControls controls;
  std::vector<flow::ScheduleEntry> schedule;
  long steps = 100;               // steps to take (in total, counting those before a restart)
  double residual_orders = 0.0;   // stop early once the residual dropped this many orders (0: never)
  flow::CflSettings cfl_control;  // automatic CFL control (steady runs; controls.cfl is the start)
};

struct ProbeConfig {
  std::string name;
  Vec3 start{}, end{};
  int count = 2;
};

struct FlowOutputConfig {
  std::string stem = "flow";   // file name stem
  std::vector<long> at_steps;  // write fields after these steps (and always at the end)
  long every = 0;              // and every so many steps (0: never)
  bool vtk = true;
  bool plot3d = true;
  bool cgns = false;          // a CGNS solution file per output step (coupling/flow_cgns_output.hpp)
  long checkpoint_every = 0;  // checkpoint every so many steps (0: only at the end)
  double checkpoint_minutes =
      10.0;  // and after a step that ends this much wall time after the last one (0: never)
  std::vector<ProbeConfig> probes;
};

// A block-to-block interface given in the deck (DESIGN.md "The time step in phases"): a patch of one
// block's face joined to a patch of another's (or the same block's). The relative index orientation comes
// from the coincident vertices unless `transform` (CGNS-style, e.g. [-2, 1, 3]) is given, in which case the
// vertices must match under it.
struct InterfaceConfig {
  int block_a = 0;  // 0-based blocks of the deck
  flow::Side side_a = flow::Side::imin;
  IndexBox cells_a;  // as flow::BoundaryRegion::cells
  int block_b = 0;
  flow::Side side_b = flow::Side::imin;
  IndexBox cells_b;
  std::optional<std::array<int, 3>> transform;  // CGNS "Transform" of a's indices to b's
  std::string origin;                           // "deck.toml:42" for messages
};

// How the blocks talk to each other and are shared out.
struct FlowConnectivityConfig {
  std::vector<InterfaceConfig> interfaces;
  // Faces (or parts) that no boundary condition or deck interface covers are joined wherever their
  // vertices coincide with another block face's (grid/interface_detection.hpp).
  bool automatic = true;
  double tolerance = 1e-6;  // coincidence, relative to the smallest edge at the vertex
  // Blocks with more cells are split along index planes into pieces of at most this many cells when the
  // case is loaded (grid/block_split.hpp); 0: never. The pieces depend on the grid and this number only,
  // never on the rank count, so any rank count runs the same pieces and agrees bit for bit.
  std::int64_t max_piece_cells = 0;
};

struct FlowConfig {
  std::string title;
  FlowFreestream freestream;
  std::vector<FlowBlockConfig> blocks;
  FlowConnectivityConfig connectivity;
  flow::Numerics numerics;  // numerics.smoother: the Gauss-Seidel ordering (flow/smoother.hpp)  //
                            // numerics.flux.gamma is not read: run_flow takes freestream.gamma
  FlowTimeConfig time;
  FlowOutputConfig output;
  // Frame C and the bodies (coupling/flow_bodies.hpp); none: every block keeps its [block.motion].
  FrameConfig frame;
  std::vector<FlowBodyConfig> bodies;
  // 1 everywhere for a non-dimensional deck; SI scales for a dimensional one (core/reference_scales.hpp).
  ReferenceScales scales;
  LoadUnits load_units = LoadUnits::si;
  // Non-dimensional length per grid unit (grid_unit / L_ref): make_grids multiplies every vertex of every
  // grid (generated or read) by it; the generators' and the grid files' numbers are in grid units.
  double grid_scale = 1.0;
  // Overset assembly ([overset]; coupling/overset_config.hpp); disabled: the blocks never overlap.
  OversetConfig overset;
  // Generated stores ([[store]]; coupling/store_config.hpp): their blocks are in `blocks` (source store).
  std::vector<StoreConfig> stores;
  // Cell quality every block must meet at load ([grid_quality]; grid/grid_quality.hpp).
  grid::QualityLimits quality;
};

struct FlowResult {
  long steps = 0;
  double time = 0.0;
  std::array<double, 5> first_l2{0, 0, 0, 0, 0};
  std::array<double, 5> last_l2{0, 0, 0, 0, 0};
  double residual_drop = 1.0;  // |L2| last / |L2| first (all equations together)
  double wall_seconds = 0.0;
  flow::PhaseTimes times;  // summed over the ranks
  double output_seconds = 0.0;
  double us_per_cell_iteration = 0.0;
  double imbalance = 1.0;  // the largest rank's cells over the mean over the ranks
  // The final solution: one entry per block; a block another rank owns is left empty (default).
  std::vector<flow::FlowBlock> blocks;
  parallel::BlockDistribution distribution;  // which rank owned which block
  std::filesystem::path checkpoint;          // the last checkpoint written
  // How the run ended, for its last line and the run log: "converged: ...", "residual target missed: ...",
  // "step limit reached", "interrupted at step N", "already finished".
  std::string stop_reason;
  bool target_missed = false;     // residual_orders set and not reached
  int interrupted_by = 0;         // the signal that stopped it (core/stop_request.hpp), 0 when none
  bool already_finished = false;  // a restart of a finished run: nothing was done or written
  // The bodies' pressure loads after every step of this process (coupling/body_loads.hpp: non-
  // dimensional, frame C axes, about each body's reference point), and the times they belong to.
  std::vector<std::vector<flow::WallLoads>> body_loads;
  std::vector<double> load_times;
  double loads_seconds = 0.0;  // wall time of the loads (their residual evaluation and reduction)
};

// The free stream's primitive state (rho = 1, a = 1).
Vec5 freestream_state(const FlowFreestream& fs);

// The deck's boundary regions of block `bc` that fall on piece p, in the piece's indices; periodic
// regions are interfaces by now (flow_connectivity.cpp).
std::vector<flow::BoundaryRegion> piece_boundaries(const FlowBlockConfig& bc, const grid::BlockPiece& p,
                                                   const std::array<int, 3>& parent_cells);

// Builds this rank's pieces of `cfg` (grids generated or read, joined, split, metrics, BCs, motion, uniform
// free stream) and the halo plan between them. Collective.
FlowBlockSet build_flow_blocks(const FlowConfig& cfg);

// What a run whose bodies move by their loads (coupling/free_flight_run.cpp) puts in place of the bodies'
// pose sources. Flow time t throughout (non-dimensional); loads are reduce_body_loads' (non-dimensional,
// frame C axes, about each body's reference point in C). Every hook is called on every rank alike, in
// the order listed; each must leave every rank in the same state (the motion is integrated redundantly
// on every rank from the reduced loads).
struct FlowMotionHooks {
  // Frame C and every body at the start (t = 0), or at a restart at the checkpoint's time, after
  // `restore` (below) has put the motion state back.
  std::function<FrameState()> frame_now;
  // Once before the first step of a fresh run: the loads of the initial state (they are frozen over step 1).
  std::function<void(const std::vector<flow::WallLoads>&)> initial_loads;
  // Before step `step` (1-based) from t0 to t1: moves the bodies over the step with the loads of t0
  // frozen and returns the frame at t1. Called once per attempt (again after `undo` for a redone step).
  std::function<FrameState(long step, double t0, double t1)> advance;
  // Sub-iterated motion (may be empty): after Newton sub-iteration m (0-based, not the last) with the
  // loads of the current iterate at t1, moves the bodies again over the step from its start and
  // returns the new frame at t1; the grids move there before the next sub-iteration (no re-assembly).
  std::function<FrameState(int m, const std::vector<flow::WallLoads>&)> sub_iterate;
  // The step failed or is redone: back to the motion state of the step's start.
  std::function<void()> undo;
  // The far field at flow time t (the atmosphere at the store's altitude); may be empty (the free stream).
  std::function<Vec5(double t)> freestream;
  // After a good step with its loads at t1: histories (telemetry, motion), captive statistics. Returns
  // whether the run goes on (go_on), or stops here (stop: ground, end of the flight, a captive phase
  // that failed to converge); `stop_reason` says why.
  std::function<StepEnd(long step, double t1, const std::vector<flow::WallLoads>&)> record;
  // Whether another step is wanted (the flow's [time] steps stay the hard limit).
  std::function<bool()> more_steps;
  // Histories: opened once before the first step (`restart`: cut back to `step` and appended), flushed
  // to the disk before every checkpoint (`sync`). Rank 0 writes; every rank calls.
  std::function<void(const RunContext& ctx, bool restart, long step)> open_histories;
  std::function<void()> sync;
  // The motion state for the checkpoint, and its restoration (restart) before frame_now.
  std::function<std::vector<double>()> save;
  std::function<void(const std::vector<double>&)> restore;
  // What the deck's motion adds to the checkpoint's deck entries (a restart with other physics is refused).
  std::vector<DeckEntry> deck_entries;
  // A few words for the progress line ("Mach 0.61  alt 6085 m  captive"), and the run's end.
  std::function<std::string()> progress_note;
  std::function<std::string()> stop_reason;
  // Flow time of the run's physical end, for the progress line's end (negative: unknown).
  std::function<double()> end_time;
};

// Runs the case; collective: every rank calls it, and the blocks are shared out over the ranks
// (parallel/block_distribution.hpp). Throws RunError on a non-physical state (after writing the last good
// checkpoint) and InputError on a bad restart file, on every rank alike.
// With `motion`, the bodies move by it instead of by their pose sources (a free flight), and
// `initial_solution` (a flow checkpoint on the same grids) gives the starting Q when not empty.
FlowResult run_flow(const FlowConfig& cfg, const RunContext& ctx, const FlowMotionHooks* motion = nullptr,
                    const std::filesystem::path& initial_solution = {});

// Checks a restart of `cfg` from `checkpoint` without writing anything: InputError when the checkpoint is
// unusable or was written by a run of another deck (naming what differs). Collective.
// `extra_entries`: what a driving motion adds to the deck's entries (FlowMotionHooks::deck_entries).
RestartCheck check_flow_restart(const FlowConfig& cfg, const std::filesystem::path& checkpoint,
                                const std::vector<DeckEntry>& extra_entries = {});

// The lines of the summary about frame C and the bodies (empty without them).
std::string describe_frame_and_bodies(const FlowConfig& cfg);

// The summary line(s) about the overset settings (empty without [overset]); coupling/overset_summary.cpp.
std::string describe_overset(const FlowConfig& cfg);

// A human-readable summary of the case for `freeflight check`.
std::string summarize(const FlowConfig& cfg);

}  // namespace freeflight::coupling
