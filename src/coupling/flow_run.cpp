#include "coupling/flow_run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"
#include "coupling/body_loads.hpp"
#include "coupling/flow_block_set.hpp"
#include "coupling/flow_cgns_output.hpp"
#include "coupling/flow_checkpoint.hpp"
#include "coupling/flow_connectivity.hpp"
#include "coupling/flow_grids.hpp"
#include "coupling/flow_output.hpp"
#include "coupling/flow_surface_output.hpp"
#include "coupling/frame_motion.hpp"
#include "coupling/loads_history.hpp"
#include "coupling/overset_run.hpp"
#include "coupling/overset_setup.hpp"
#include "coupling/restart_deck.hpp"
#include "coupling/run_loop.hpp"
#include "flow/block_pose.hpp"
#include "flow/gas.hpp"
#include "flow/step_phases.hpp"
#include "grid/derived_block.hpp"
#include "grid/metrics.hpp"
#include "grid/plot3d.hpp"
#include "io/csv_table.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {

namespace {

const char* equation_name(int e) {
  static const char* names[] = {"mass", "x-momentum", "y-momentum", "z-momentum", "energy", "pressure"};
  return names[e];
}

double total(const std::array<double, 5>& a) {
  double s = 0.0;
  for (double v : a) s += v * v;
  return std::sqrt(s);
}

// `time` is t* (units of L_ref / a_inf); a dimensional case adds `time_s`, the same time in seconds.
std::vector<std::string> residual_columns(const ReferenceScales& scales) {
  std::vector<std::string> c = {"step", "time"};
  if (scales.dimensional) c.push_back("time_s");
  for (const char* e : {"mass", "xmom", "ymom", "zmom", "energy"}) c.push_back(fmt::format("l2_{}", e));
  for (const char* e : {"mass", "xmom", "ymom", "zmom", "energy"}) c.push_back(fmt::format("l2_{}_norm", e));
  c.push_back("l2_norm");
  return c;
}

void write_residual_row(io::CsvTable& csv, const ResidualRow& r, const std::array<double, 5>& first,
                        const ReferenceScales& scales) {
  std::vector<double> row = {double(r.step), r.time};
  if (scales.dimensional) row.push_back(r.time * scales.time());
  for (double v : r.l2) row.push_back(v);
  // An equation whose first residual is exactly zero (a 2-D case's z-momentum) is normalised by 1.
  for (int c = 0; c < 5; ++c) row.push_back(r.l2[c] / (first[c] > 0.0 ? first[c] : 1.0));
  const double t0 = total(first);
  row.push_back(total(r.l2) / (t0 > 0.0 ? t0 : 1.0));
  csv.row(row);
}

// Q^n and Q^{n-1} of one block, concatenated, as a checkpoint holds them. After a failed step the last
// good level is (q_n, q_nm1); after a good one it is (q, q_n).
std::vector<double> checkpoint_levels(const flow::FlowBlock& fb, bool from_previous_level) {
  const LargeVector<double>& a = from_previous_level ? fb.q_n.storage() : fb.q.storage();
  const LargeVector<double>& b = from_previous_level ? fb.q_nm1.storage() : fb.q_n.storage();
  std::vector<double> both(a.begin(), a.end());
  both.insert(both.end(), b.begin(), b.end());
  return both;
}

void write_checkpoint(const std::filesystem::path& file, const FlowBlockSet& set, const FlowRunState& run,
                      const CheckpointMeta& meta, bool from_previous_level) {
  std::vector<std::size_t> local_of(set.distribution.blocks(), 0);
  for (std::size_t i = 0; i < set.distribution.local.size(); ++i) local_of[set.distribution.local[i]] = i;
  write_flow_checkpoint(file, meta, run, set.distribution, [&](std::size_t b) {
    return checkpoint_levels(set.local[local_of[b]], from_previous_level);
  });
}

}  // namespace

std::vector<flow::BoundaryRegion> piece_boundaries(const FlowBlockConfig& bc, const grid::BlockPiece& p,
                                                   const std::array<int, 3>& parent_cells) {
  std::vector<flow::BoundaryRegion> out;
  for (const flow::BoundaryRegion& r : bc.boundaries) {
    if (r.kind == flow::BcKind::periodic) continue;
    if (const std::optional<IndexBox> c = grid::clip_to_piece(r.side, r.cells, p, parent_cells))
      out.push_back({r.kind, r.side, *c, r.body});
  }
  return out;
}

namespace {

// Every rank makes every grid (cheap next to a block's flow arrays) to learn the sizes and names and to
// join the blocks; the pieces depend on the grids and max_piece_cells only. A rank sets up only the
// pieces it owns (parallel/block_distribution.hpp), then fills their ghost vertices from their neighbours
// so that ghost cells have their true geometry. `hashes` gets every deck block's grid hash
// (coupling/restart_deck.hpp).
// With `assembler` and an overset case, also the overset assembler of every piece (every rank builds all).
FlowBlockSet distribute_flow_blocks(const FlowConfig& cfg, std::vector<std::uint64_t>& hashes,
                                    std::optional<overset::Assembler>* assembler = nullptr) {
  FlowBlockSet set;
  std::vector<grid::StructuredBlock> grids;
  std::vector<grid::BlockInterface> joins;
  parallel::collectively([&] {
    std::vector<grid::BlockInterface> from_files;
    grids = make_grids(cfg, &from_files);
    joins = connect_blocks(cfg, grids, from_files);
  });
  for (const grid::StructuredBlock& g : grids) hashes.push_back(grid_hash(g));
  std::vector<std::array<int, 3>> parent_cells;
  for (const grid::StructuredBlock& g : grids) parent_cells.push_back(g.cells());
  set.pieces = grid::split_blocks(parent_cells, cfg.connectivity.max_piece_cells);
  set.interfaces = grid::piece_interfaces(set.pieces, parent_cells, joins);
  std::vector<int> pieces_of(grids.size(), 0), number(set.pieces.size(), 0);
  for (std::size_t p = 0; p < set.pieces.size(); ++p)
    number[p] = ++pieces_of[std::size_t(set.pieces[p].parent)];
  std::vector<std::int64_t> counts;
  for (std::size_t p = 0; p < set.pieces.size(); ++p) {
    const grid::BlockPiece& pc = set.pieces[p];
    const grid::StructuredBlock& g = grids[std::size_t(pc.parent)];
    counts.push_back(pc.cells.count());
    set.names.push_back(pieces_of[std::size_t(pc.parent)] == 1 ? g.name()
                                                               : fmt::format("{}/{}", g.name(), number[p]));
    set.labels.push_back(grid::describe(g));
    set.cells.push_back({pc.cells.size(0), pc.cells.size(1), pc.cells.size(2)});
  }
  set.distribution = parallel::distribute_blocks(counts, parallel::size(), parallel::rank());
  const Vec5 w_inf = freestream_state(cfg.freestream);
  flow::BlockHalos vertex_halos;
  parallel::collectively([&] {
    set.halos = flow::BlockHalos(
        flow::build_halo_plan(flow::HaloKind::cells, set.cells, set.interfaces, set.distribution));
    vertex_halos = flow::BlockHalos(
        flow::build_halo_plan(flow::HaloKind::vertices, set.cells, set.interfaces, set.distribution));
    // A rank checks the geometry of the deck blocks it holds pieces of (each once).
    std::vector<char> checked(grids.size(), 0);
    for (std::size_t p : set.distribution.local) {
      const grid::BlockPiece& pc = set.pieces[p];
      const std::size_t b = std::size_t(pc.parent);
      if (!checked[b]) grid::validate_geometry(grids[b]);
      checked[b] = 1;
      flow::FlowBlock fb;
      fb.grid = grid::extract_cells(grids[b], pc.cells, set.names[p], int(p));
      fb.grid.set_source(grids[b].source());
      fb.boundaries = piece_boundaries(cfg.blocks[b], pc, parent_cells[b]);
      fb.motion = cfg.blocks[b].motion;
      set.local.push_back(std::move(fb));
    }
  });
  if (assembler && cfg.overset.enabled)
    parallel::collectively([&] {
      assembler->emplace(make_overset_assembler(cfg, grids, set.pieces, set.interfaces, set.names));
    });
  grids.clear();
  parallel::collectively([&] {
    for (flow::FlowBlock& fb : set.local) flow::initialise_block(fb, w_inf, cfg.freestream.gamma);
  });
  flow::connect_ghost_vertices(set.local, vertex_halos);  // collective: ghost vertices cross ranks
  return set;
}

// What every rank learns after a step: the global L2 norms and the first failure, if any.
struct GlobalStep {
  std::array<double, 5> l2{0, 0, 0, 0, 0};
  bool threw = false;  // a rank's step threw (not a bad cell): every rank rethrows
  bool failed = false;
  long failure = 0;     // (sub-iteration) * blocks + block of the first failure, as one rank would find it
  int stop_signal = 0;  // the first rank's (in rank order) pending SIGINT / SIGTERM, 0: none
  bool checkpoint_due = false;  // rank 0's wall clock says a periodic checkpoint is due
};

// Per-block residual sums of every rank merged exactly and added in block order, whoever owns which
// block: the norms are bit for bit those of one rank stepping every block (flow::l2_of). The failures
// travel in the same message: one collective call per step.
GlobalStep reduce_step(const FlowBlockSet& set, const flow::StepOutcome& o, int failed_sub_iteration,
                       bool threw, int stop_signal, bool checkpoint_due) {
  const parallel::BlockDistribution& d = set.distribution;
  const std::size_t nb = d.blocks(), nr = std::size_t(d.ranks);
  // Per block 6 sums, then per rank: failure key, threw, stop signal; then rank 0's checkpoint flag.
  std::vector<double> table(nb * 6 + 3 * nr + 1, 0.0);
  if (threw) table[nb * 6 + nr + std::size_t(d.rank)] = 1.0;
  if (stop_signal != 0) table[nb * 6 + 2 * nr + std::size_t(d.rank)] = double(stop_signal);
  if (d.rank == 0 && checkpoint_due) table[nb * 6 + 3 * nr] = 1.0;
  for (std::size_t i = 0; i < o.block_sums.size() && i < d.local.size(); ++i) {
    const flow::ResidualSums& s = o.block_sums[i];
    for (int c = 0; c < 5; ++c) table[d.local[i] * 6 + std::size_t(c)] = s.sum_sq[std::size_t(c)];
    table[d.local[i] * 6 + 5] = double(s.cells);
  }
  if (o.failed)
    table[nb * 6 + std::size_t(d.rank)] =
        1.0 + double(failed_sub_iteration) * double(nb) + double(d.local[std::size_t(o.block)]);
  parallel::merge_disjoint(table);
  std::vector<flow::ResidualSums> sums(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    for (int c = 0; c < 5; ++c) sums[b].sum_sq[std::size_t(c)] = table[b * 6 + std::size_t(c)];
    sums[b].cells = std::int64_t(table[b * 6 + 5]);
  }
  GlobalStep g;
  g.l2 = flow::l2_of(sums);
  for (std::size_t r = 0; r < nr; ++r) g.threw = g.threw || table[nb * 6 + nr + r] != 0.0;
  for (std::size_t r = nr; r-- > 0;)
    if (table[nb * 6 + 2 * nr + r] != 0.0) g.stop_signal = int(table[nb * 6 + 2 * nr + r]);
  g.checkpoint_due = table[nb * 6 + 3 * nr] != 0.0;
  for (int r = 0; r < d.ranks; ++r) {
    const double key = table[nb * 6 + std::size_t(r)];
    if (key > 0.0 && (!g.failed || long(key) - 1 < g.failure)) {
      g.failed = true;
      g.failure = long(key) - 1;
    }
  }
  return g;
}

// Phase times and cell counts summed over the ranks (CPU seconds, so us per cell compares with 1 rank).
flow::PhaseTimes sum_over_ranks(const flow::PhaseTimes& t) {
  std::vector<double> v = {t.motion,
                           t.bcs,
                           t.residual,
                           t.jacobians,
                           t.sweeps,
                           t.update,
                           double(t.cell_iterations),
                           t.exchange,
                           t.overset,
                           double(t.limited_updates),
                           double(t.operator_builds),
                           double(t.operator_reuses)};
  parallel::sum(v);
  flow::PhaseTimes s = t;
  s.motion = v[0];
  s.bcs = v[1];
  s.residual = v[2];
  s.jacobians = v[3];
  s.sweeps = v[4];
  s.update = v[5];
  s.cell_iterations = long(v[6]);
  s.exchange = v[7];
  s.overset = v[8];
  s.limited_updates = long(v[9]);
  s.operator_builds = long(v[10]);
  s.operator_reuses = long(v[11]);
  return s;
}

}  // namespace

Vec5 freestream_state(const FlowFreestream& fs) {
  return flow::freestream_primitive(fs.mach, fs.alpha, fs.beta, fs.gamma);
}

FlowBlockSet build_flow_blocks(const FlowConfig& cfg) {
  std::vector<std::uint64_t> hashes;
  return distribute_flow_blocks(cfg, hashes);
}

namespace {

// Why a run held in `run` is already done under `cfg`; empty when it is not.
std::string finished_reason(const FlowConfig& cfg, const FlowRunState& run) {
  if (run.state.steps_done >= cfg.time.steps)
    return fmt::format("it has done its {} steps", run.state.steps_done);
  if (cfg.time.residual_orders > 0.0 && !run.history.empty()) {
    const double t0 = total(run.first_l2);
    const double drop = total(run.history.back().l2) / (t0 > 0.0 ? t0 : 1.0);
    if (drop <= std::pow(10.0, -cfg.time.residual_orders))
      return fmt::format("its residual dropped {:.2f} orders by step {}", -std::log10(drop),
                         run.state.steps_done);
  }
  return {};
}

}  // namespace

RestartCheck check_flow_restart(const FlowConfig& cfg, const std::filesystem::path& checkpoint,
                                const std::vector<DeckEntry>& extra_entries) {
  RestartCheck rc;
  parallel::collectively([&] {
    const FlowCheckpoint cp = read_flow_checkpoint(checkpoint, [](std::size_t) { return false; });
    const std::vector<grid::StructuredBlock> grids = make_grids(cfg);
    std::vector<std::uint64_t> hashes;
    std::vector<std::array<int, 3>> cells;
    for (const grid::StructuredBlock& g : grids) {
      hashes.push_back(grid_hash(g));
      cells.push_back(g.cells());
    }
    // The deck entries first: a changed max_piece_cells is named as such, not as a count of pieces.
    std::vector<DeckEntry> entries = flow_deck_entries(cfg, hashes);
    entries.insert(entries.end(), extra_entries.begin(), extra_entries.end());
    rc.allowed_changes = check_restart_deck(checkpoint.string(), cp.meta.deck, entries, cp.meta.step);
    const std::size_t pieces = grid::split_blocks(cells, cfg.connectivity.max_piece_cells).size();
    if (cp.q.size() != pieces)
      throw InputError(fmt::format("{}: holds {} block piece(s), the case has {}", checkpoint.string(),
                                   cp.q.size(), pieces));
    rc.step = cp.meta.step;
    rc.finished_note = finished_reason(cfg, cp.run);
    rc.finished = !rc.finished_note.empty();
  });
  return rc;
}

namespace {

// One flow run driven by the run skeleton (coupling/run_loop.hpp): the state that lives through the run
// and the hooks of the loop, each a member function. The integrator's slots for frame C, the grid poses
// and the body loads are marked "Slot:".
class FlowRunner {
 public:
  FlowRunner(const FlowConfig& cfg, const RunContext& ctx, const FlowMotionHooks* motion,
             const std::filesystem::path& initial_solution);
  FlowResult run();

 private:
  void report_balance();
  // Restores the checkpoint being restarted from; true when that run is already finished (nothing done).
  bool restart();
  // Q^n and Q^{n-1} of every piece from a flow checkpoint on the same grids (a converged captive
  // solution); the run itself starts at step 0, t = 0.
  void start_from(const std::filesystem::path& file);
  // Sub-iterated motion: the step's phases with the motion moved again after each Newton sub-iteration.
  flow::StepOutcome step_with_motion(std::span<const flow::GridPose> poses);
  RunDriver driver();
  RunSchedule schedule() const;
  // The hooks.
  void step(long step);
  StepAgreement reduce(const StepRequests& requests);
  void fail() const;
  StepEnd record();
  void progress() const;
  void write_fields(long step);
  GoodCheckpoint checkpoint(CheckpointLevel level, const std::string& stop_reason);
  std::string finish();
  void conclude(const RunEnd& end);
  // Frame C at time t from the pose sources, and the grid poses of this rank's pieces at it.
  std::vector<flow::GridPose> frame_at(double t);
  void keep_frame(FrameState fs);  // the frame the grids are now at: output, checkpoint
  std::vector<flow::WallLoads> body_loads();
  // The overset assembly at the grids' poses of time t (after frame_at(t) in a framed run); fresh: the
  // cells uncovered since the last assembly get every time level interpolated.
  void assemble_overset(double t, bool fresh);
  // Every piece's pose in C at time t from the pose sources (no state changes).
  std::vector<RigidTransform> overset_poses(double t) const;
  flow::OversetFill* overset_fill() { return m_overset ? m_overset->fill() : nullptr; }

  using clock = std::chrono::steady_clock;
  const FlowConfig& m_cfg;
  const RunContext& m_ctx;
  const clock::time_point m_start = clock::now();
  const double m_gamma;
  Vec5 m_w_inf;  // the far field: the free stream, or the atmosphere at the store's altitude (m_motion)
  flow::Numerics m_num;
  // Which blocks' implicit operators may serve the next sub-iteration (flow/operator_reuse.hpp). Not in
  // the checkpoints: a restarted run builds at its first sub-iteration.
  flow::OperatorReuse m_reuse;
  const bool m_root = parallel::is_root();
  std::vector<std::uint64_t> m_hashes;
  FlowBlockSet m_set;
  // The velocity the output's relative fields are taken against, per block of this rank (set.local):
  // V_C on every block with frame C (DESIGN.md "Flow solver"), else each block's [block.motion] velocity.
  std::vector<Vec3> m_frame_velocity;
  // Frame C (coupling/frame_motion.hpp): with bodies or a [frame], every grid's pose comes from the frame
  // and the bodies' pose sources; without, each block keeps its legacy [block.motion] (flow::pose_of).
  bool m_framed = false;
  std::vector<int> m_block_body;  // per deck block: its body, -1 fixed in C
  FrameState m_frame;             // at the time the grids are at
  std::vector<LoadsFormat> m_load_formats;
  std::vector<LoadsHistory> m_loads;  // rank 0's, per body
  FlowResult m_res;
  FlowRunState m_run;
  bool m_have_first = false;
  CheckpointMeta m_meta;  // what the checkpoints record of this deck, so a restart with another is refused
  GoodCheckpoint m_restart;
  std::filesystem::path m_ckpt;
  io::CsvTable m_csv;  // rank 0's
  // Automatic CFL control (flow/cfl_controller.hpp): st.cfl is the controller's CFL. A deck's CFL schedule
  // stays in charge: its value in force is the ceiling, and an entry at this step restarts the control
  // from its value (not again when the step is redone). Without one the ceiling is cfl_max.
  bool m_auto_cfl = false;
  bool m_cfl_scheduled = false;
  flow::CflSettings m_cfl_rules;
  long m_redoing = 0;
  bool m_converged = false;
  // The step in hand.
  long m_step = 0;
  flow::StepControls m_ctl;
  FlowRunState m_before;
  long m_sub_before = 0;
  flow::StepOutcome m_outcome;
  std::exception_ptr m_step_error;
  GlobalStep m_global;
  // Overset (coupling/overset_run.hpp): assembled before every step whose poses changed.
  std::unique_ptr<OversetRun> m_overset;
  std::optional<OrphanExcess> m_orphan_excess;  // this step's assembly left too many orphans
  // A free flight's motion (coupling/free_flight_run.cpp), in place of the bodies' pose sources; null
  // otherwise.
  const FlowMotionHooks* m_motion = nullptr;
  std::filesystem::path m_initial_solution;
  std::string m_motion_failure;  // this step's motion failed (every rank alike): the message
  bool m_motion_stop = false;    // the motion ended the run (ground, end of the flight)
};

FlowRunner::FlowRunner(const FlowConfig& cfg, const RunContext& ctx, const FlowMotionHooks* motion,
                       const std::filesystem::path& initial_solution)
    : m_cfg(cfg),
      m_ctx(ctx),
      m_gamma(cfg.freestream.gamma),
      m_w_inf(freestream_state(cfg.freestream)),
      m_num(cfg.numerics),
      m_motion(motion),
      m_initial_solution(initial_solution) {
  m_num.flux.gamma = m_gamma;
  std::optional<overset::Assembler> assembler;
  m_set = distribute_flow_blocks(cfg, m_hashes, &assembler);
  if (assembler) m_overset = std::make_unique<OversetRun>(std::move(*assembler), cfg.overset.max_orphans);
  m_frame_velocity = legacy_frame_velocities(m_set);
  m_framed = m_motion || !cfg.bodies.empty() || cfg.frame.follow_body >= 0 || norm(cfg.frame.velocity) > 0.0;
  if (m_framed) {
    m_block_body = body_of_blocks(cfg.bodies, cfg.blocks.size());
    // The grids start at the bodies' poses of t = 0 (ghost vertices were joined at the reference pose).
    if (m_motion) {
      m_frame = m_motion->frame_now();
      flow::set_grid_poses(m_set.local, grid_poses(m_set, m_block_body, m_frame), m_res.times);
      keep_frame(m_frame);
    } else {
      flow::set_grid_poses(m_set.local, frame_at(0.0), m_res.times);
    }
  }
  if (m_overset) assemble_overset(0.0, false);
  // The coefficients' dynamic pressure: the air relative to each body's reference point at t = 0, else
  // the free stream's, else rho_inf a_inf^2 / 2 (still air and a body at rest).
  const FrameState f0 = frame_state(cfg.frame, cfg.bodies, 0.0);
  for (std::size_t b = 0; b < cfg.bodies.size(); ++b) {
    const Vec3 v_ref = f0.inertial[b].velocity_at(f0.inertial[b].pose.apply(cfg.bodies[b].reference_point));
    double mach = norm(flow::velocity_of(m_w_inf) - v_ref);
    if (!(mach > 0.0)) mach = cfg.freestream.mach > 0.0 ? cfg.freestream.mach : 1.0;
    LoadsFormat f;
    f.scales = cfg.scales;
    f.units = cfg.load_units;
    f.mach_ref = mach;
    f.reference_area = cfg.bodies[b].reference_area;
    f.reference_length = cfg.bodies[b].reference_length;
    m_load_formats.push_back(f);
  }
  m_meta.deck = flow_deck_entries(cfg, m_hashes);
  if (m_motion)
    m_meta.deck.insert(m_meta.deck.end(), m_motion->deck_entries.begin(), m_motion->deck_entries.end());
  m_meta.fingerprint = physics_fingerprint(m_meta.deck);
  m_ckpt = ctx.output_dir / (cfg.output.stem + ".checkpoint");
  m_auto_cfl = cfg.time.integrator == flow::Integrator::steady && cfg.time.cfl_control.enabled;
  m_cfl_scheduled = std::any_of(cfg.time.schedule.begin(), cfg.time.schedule.end(),
                                [](const flow::ScheduleEntry& e) { return bool(e.cfl); });
  m_cfl_rules = cfg.time.cfl_control;
}

// The balance of cells over the ranks (the slowest rank sets the pace): the imbalance is the largest
// rank's cells over the mean.
void FlowRunner::report_balance() {
  const parallel::BlockDistribution& dist = m_set.distribution;
  std::vector<std::int64_t> counts;
  for (const std::array<int, 3>& n : m_set.cells) counts.push_back(std::int64_t(n[0]) * n[1] * n[2]);
  const std::vector<std::int64_t> load = parallel::cells_per_rank(dist, counts);
  std::int64_t total = 0, largest = 0;
  for (const std::int64_t c : load) {
    total += c;
    largest = std::max(largest, c);
  }
  std::string s;
  for (std::size_t r = 0; r < load.size(); ++r) s += fmt::format("{}{}", r ? ", " : "", load[r]);
  m_res.imbalance = total > 0 ? double(largest) * double(dist.ranks) / double(total) : 1.0;
  if (dist.ranks > 1 || m_set.pieces.size() > m_cfg.blocks.size())
    log::info(
        "{} block(s) in {} piece(s), {} interface patch(es), on {} rank(s); cells per rank: {} "
        "(imbalance {:.3f}: the largest over the mean)",
        m_cfg.blocks.size(), dist.blocks(), m_set.interfaces.size(), dist.ranks, s, m_res.imbalance);
  if (dist.ranks > int(dist.blocks()))
    log::info("{} of the {} ranks own no piece: set [partition] max_piece_cells to split the blocks",
              dist.ranks - int(dist.blocks()), dist.ranks);
}

bool FlowRunner::restart() {
  const parallel::BlockDistribution& dist = m_set.distribution;
  std::vector<flow::FlowBlock>& blocks = m_set.local;
  flow::StepState& st = m_run.state;
  // Each rank reads the shared checkpoint's header and its own blocks: any rank count may continue.
  FlowCheckpoint cp;
  std::vector<std::string> allowed;
  parallel::collectively([&] {
    cp = read_flow_checkpoint(m_ctx.restart_from,
                              [&](std::size_t b) { return b < dist.blocks() && dist.owns(b); });
    allowed = check_restart_deck(m_ctx.restart_from.string(), cp.meta.deck, m_meta.deck, cp.meta.step);
    if (cp.q.size() != dist.blocks())
      throw InputError(fmt::format("{}: holds {} block piece(s), the case has {}",
                                   m_ctx.restart_from.string(), cp.q.size(), dist.blocks()));
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const std::size_t b = dist.local[i];
      if (cp.q[b].size() != blocks[i].q.storage().size() ||
          cp.q_prev[b].size() != blocks[i].q.storage().size())
        throw InputError(fmt::format("{}: block {} has another size than in the case",
                                     m_ctx.restart_from.string(), b + 1));
      blocks[i].q.storage().assign(cp.q[b].begin(), cp.q[b].end());
      blocks[i].q_n.storage().assign(cp.q_prev[b].begin(), cp.q_prev[b].end());
    }
  });
  m_run = std::move(cp.run);
  m_have_first = !m_run.history.empty();
  for (const std::string& a : allowed) log::info("restart: changed since the checkpoint: {}", a);
  const std::string done = finished_reason(m_cfg, m_run);
  if (!done.empty()) {
    // A restart of a finished run does nothing: no step, no file.
    m_res.already_finished = true;
    m_res.steps = st.steps_done;
    m_res.time = st.time;
    m_res.checkpoint = m_ctx.restart_from;
    m_res.stop_reason = fmt::format("already finished: {}; nothing to do", done);
    log::info("{}: {}", m_ctx.restart_from.string(), m_res.stop_reason);
    return true;
  }
  m_restart = {m_ctx.restart_from, st.steps_done};
  if (m_motion) {
    if (m_run.motion_state.empty())
      throw InputError(
          fmt::format("{}: holds no free-flight motion state (a flow run's checkpoint): give it as "
                      "[free_flight] initial_solution instead",
                      m_ctx.restart_from.string()));
    parallel::collectively([&] { m_motion->restore(m_run.motion_state); });
    if (!m_motion->more_steps()) {
      // The flight it continues had ended (its end time, the ground): nothing to do, no file.
      m_res.already_finished = true;
      m_res.steps = st.steps_done;
      m_res.time = st.time;
      m_res.checkpoint = m_ctx.restart_from;
      m_res.stop_reason = fmt::format("already finished: {}; nothing to do", m_motion->stop_reason());
      log::info("{}: {}", m_ctx.restart_from.string(), m_res.stop_reason);
      return true;
    }
    if (m_motion->freestream) m_w_inf = m_motion->freestream(st.time);
  }
  if (m_framed && m_run.bodies.size() == m_cfg.bodies.size()) {
    // Frame C and the bodies' poses as the checkpoint holds them (a free flight's come from its 6-DOF,
    // not from a closed form).
    FrameState fs;
    fs.time = st.time;
    fs.offset = m_run.frame_offset;
    fs.velocity = m_run.frame_velocity;
    fs.in_c = m_run.bodies;
    for (const motion::BodyKinematics& c : fs.in_c) {
      motion::BodyKinematics k = c;
      k.pose = RigidTransform::translation(fs.offset) * c.pose;
      k.velocity = c.velocity + fs.velocity;
      fs.inertial.push_back(k);
    }
    flow::set_grid_poses(blocks, grid_poses(m_set, m_block_body, fs), m_res.times);
    keep_frame(std::move(fs));
  } else if (m_framed) {
    flow::set_grid_poses(blocks, frame_at(st.time), m_res.times);
  } else {
    for (flow::FlowBlock& fb : blocks) flow::set_grid_pose(fb, flow::pose_of(fb.motion, st.time));
  }
  if (m_overset) {
    // The assembly history of the straight run: the poses of the step before (the fresh cells' Q^{n-1}
    // stencils are found at them), then those of the checkpoint's step.
    if (st.steps_done >= 1 && m_motion) {
      // A free flight's earlier poses come from its 6-DOF: the checkpoint holds them.
      std::vector<RigidTransform> body_poses;
      for (const motion::BodyKinematics& k : m_run.previous_bodies) body_poses.push_back(k.pose);
      if (body_poses.size() == m_cfg.bodies.size())
        m_overset->assemble(m_set, piece_poses(m_set, m_block_body, body_poses), m_gamma, false);
    } else if (st.steps_done >= 1) {
      m_overset->assemble(m_set,
                          overset_poses(m_run.history.size() >= 2 ? m_run.history.end()[-2].time : 0.0),
                          m_gamma, false);
    }
    assemble_overset(st.time, false);
  }
  log::info("restarting from {} at step {} (t = {})", m_ctx.restart_from.string(), st.steps_done, st.time);
  return false;
}

RunSchedule FlowRunner::schedule() const {
  RunSchedule s;
  s.output_at = m_cfg.output.at_steps;
  s.output_every = m_cfg.output.every;
  s.checkpoint_every = m_cfg.output.checkpoint_every;
  s.checkpoint_minutes = m_cfg.output.checkpoint_minutes;
  s.progress = ProgressAt::before_files;  // a step is reported as soon as its residual is known
  s.restart = m_restart;
  return s;
}

RunDriver FlowRunner::driver() {
  RunDriver d;
  d.steps_done = [this] { return m_run.state.steps_done; };
  // Histories reach the disk before the checkpoint that stands for them: a restart never misses a row.
  // Slot: the loads histories, one per body, open here too.
  d.open_histories = [this] {
    parallel::collectively([&] {
      if (!m_root) return;
      for (const std::filesystem::path& f : flow_checkpoint_files(m_ckpt)) m_ctx.record_output(f);
      m_ctx.record_output(m_ctx.output_dir / "residuals.csv");
      m_csv = io::CsvTable(m_ctx.output_dir / "residuals.csv", residual_columns(m_cfg.scales));
      for (const ResidualRow& r : m_run.history) write_residual_row(m_csv, r, m_run.first_l2, m_cfg.scales);
      m_csv.flush();
      if (m_overset) {
        m_ctx.record_output(m_ctx.output_dir / "overset.csv");
        m_ctx.record_output(m_ctx.output_dir / "orphans.csv");
        m_overset->open_histories(m_ctx.output_dir, m_run.state.steps_done, !m_ctx.restart_from.empty());
      }
      // One loads history per body; a restart cuts each back to its step and appends.
      for (std::size_t b = 0; b < m_cfg.bodies.size(); ++b) {
        const std::filesystem::path f = loads_file(m_ctx.output_dir, m_cfg.bodies[b].name);
        m_ctx.record_output(f);
        m_loads.push_back(m_ctx.restart_from.empty()
                              ? LoadsHistory(f, m_load_formats[b])
                              : LoadsHistory::resume(f, m_load_formats[b], m_run.state.steps_done));
      }
    });
    if (m_motion) {
      // A fresh run: the initial state's loads, frozen over the first step (and in its first rows).
      if (m_ctx.restart_from.empty()) m_motion->initial_loads(body_loads());
      m_motion->open_histories(m_ctx, !m_ctx.restart_from.empty(), m_run.state.steps_done);
    }
  };
  d.more_steps = [this] {
    return m_run.state.steps_done < m_cfg.time.steps && (!m_motion || m_motion->more_steps());
  };
  // Slot: before_step sets frame C (V_C, X_C) and every block's flow::GridPose of the step.
  d.step = [this](long s) { step(s); };
  d.reduce = [this](const StepRequests& r) { return reduce(r); };
  d.fail = [this] { fail(); };
  d.record = [this] { return record(); };
  d.output = [this](long s) { write_fields(s); };
  d.checkpoint = [this](CheckpointLevel l, const std::string& why) { return checkpoint(l, why); };
  d.progress = [this] { progress(); };
  d.finish = [this] { return finish(); };
  return d;
}

void FlowRunner::step(long step) {
  flow::StepState& st = m_run.state;
  m_step = step;
  m_ctl = flow::controls_at(m_cfg.time.controls, m_cfg.time.schedule, step);
  if (m_auto_cfl) {
    const bool scheduled =
        std::any_of(m_cfg.time.schedule.begin(), m_cfg.time.schedule.end(),
                    [&](const flow::ScheduleEntry& e) { return e.at_step == step && e.cfl; });
    if (st.cfl <= 0.0 || (scheduled && m_redoing != step)) st.cfl = m_ctl.cfl;
    if (m_cfl_scheduled) m_cfl_rules.max = m_ctl.cfl;
    m_ctl.cfl = st.cfl;
  }
  m_before = m_run;
  m_sub_before = m_res.times.sub_iterations;
  m_outcome = {};
  m_step_error = nullptr;
  m_orphan_excess.reset();
  m_motion_failure.clear();
  // The one call of the flow step (the gridpose helper's begin_step takes the step's poses through it).
  try {
    const double t_new = m_cfg.time.integrator == flow::Integrator::steady ? st.time : st.time + m_ctl.dt;
    std::vector<flow::GridPose> poses;  // none: each block's legacy motion at the step's end
    if (m_motion) {
      // The bodies moved over the step by the loads of its start (a motion failure is every rank's).
      try {
        m_frame = m_motion->advance(step, st.time, t_new);
      } catch (const RunError& e) {
        m_motion_failure = e.what();
        return;
      }
      poses = grid_poses(m_set, m_block_body, m_frame);
      if (m_motion->freestream) m_w_inf = m_motion->freestream(t_new);
    } else if (m_framed) {
      poses = frame_at(t_new);
    }
    if (m_overset) {
      // The assembly at the step's poses, and the uncovered cells' levels, before the flow solve.
      assemble_overset(t_new, true);
      m_orphan_excess = m_overset->excess(m_set);
      if (m_orphan_excess) {
        // No step: the levels shift as begin_step would, so the failed step's checkpoint (last good
        // level: Q^n) holds the state reached.
        for (flow::FlowBlock& fb : m_set.local) {
          if (m_cfg.time.integrator == flow::Integrator::bdf2) fb.q_nm1 = fb.q_n;
          fb.q_n = fb.q;
        }
        return;
      }
    }
    if (m_motion && m_motion->sub_iterate && m_ctl.newton > 1 &&
        m_cfg.time.integrator != flow::Integrator::steady)
      m_outcome = step_with_motion(poses);
    else
      m_outcome = flow::advance_step(m_set.local, m_set.halos, m_num, m_cfg.time.integrator, m_ctl, m_w_inf,
                                     st, m_res.times, poses, overset_fill(), &m_reuse);
  } catch (...) {
    m_step_error = std::current_exception();
  }
}

StepAgreement FlowRunner::reduce(const StepRequests& requests) {
  // Slot: the body loads of the step are summed over the ranks here, in the same fixed block order.
  m_global = reduce_step(m_set, m_outcome, int(m_res.times.sub_iterations - m_sub_before - 1),
                         m_step_error != nullptr, requests.stop_signal, requests.checkpoint_due);
  if (m_global.threw) parallel::rethrow_first_error(m_step_error);
  StepAgreement a;
  a.stop_signal = m_global.stop_signal;
  a.checkpoint_due = m_global.checkpoint_due;
  if (!m_motion_failure.empty()) {  // every rank integrates the same motion: every rank failed alike
    m_run = m_before;
    if (m_motion->freestream) m_w_inf = m_motion->freestream(m_run.state.time);
    m_motion->undo();
    a.verdict = StepVerdict::failed;
    return a;
  }
  if (m_orphan_excess) {  // every rank assembled alike: every rank has the same excess
    // The failed step's orphans reach orphans.csv, so that the user sees where they are.
    parallel::collectively([&] {
      if (!m_root) return;
      const flow::StepState& st = m_before.state;
      m_overset->record(m_set, m_step,
                        m_cfg.time.integrator == flow::Integrator::steady ? st.time : st.time + m_ctl.dt);
      m_overset->flush();
    });
    m_run = m_before;
    if (m_motion) m_motion->undo();
    a.verdict = StepVerdict::failed;
    return a;
  }
  if (!m_global.failed) return a;
  // Every rank goes back to the step's start. Under the automatic CFL control the step is redone from
  // its saved state (q_n) with the CFL cut, while the cut stays above the floor. Every rank's blocks
  // rebuild their operators, as one rank stepping every block would (its failed sub-iteration
  // invalidated them all): the redo does not depend on which rank's block failed.
  m_run = m_before;
  m_reuse.invalidate();
  flow::StepState& st = m_run.state;
  const std::optional<double> retry =
      m_auto_cfl ? flow::cfl_after_failed_step(m_cfl_rules, st.cfl) : std::nullopt;
  if (!retry) {
    if (m_motion) m_motion->undo();
    a.verdict = StepVerdict::failed;
    return a;
  }
  for (flow::FlowBlock& fb : m_set.local) fb.q = fb.q_n;
  log::info("step {}: non-physical update at CFL {:.3g}; redoing the step at CFL {:.3g}", m_step, st.cfl,
            *retry);
  st.cfl = *retry;
  m_redoing = m_step;
  a.verdict = StepVerdict::redo;
  return a;
}

// The owner of the first bad block (the block one rank stepping all of them would have named) says what
// went wrong; the last good level is in the checkpoint by now.
void FlowRunner::fail() const {
  const parallel::BlockDistribution& dist = m_set.distribution;
  const flow::StepState& st = m_run.state;
  if (!m_motion_failure.empty())
    throw RunError(fmt::format("step {}: {}; the checkpoint of step {} is kept in {}", m_step,
                               m_motion_failure, st.steps_done, m_ckpt.string()));
  if (m_orphan_excess)
    throw RunError(
        fmt::format("step {}: the overset assembly left {} orphan(s), more than [overset] max_orphans = {}; "
                    "the first: {} "
                    "(every orphan in orphans.csv; `freeflight grid` writes the assembly for ParaView); the "
                    "checkpoint of "
                    "step {} is kept in {}",
                    m_step, m_orphan_excess->orphans, m_orphan_excess->limit, m_orphan_excess->first,
                    st.steps_done, m_ckpt.string()));
  const flow::StepOutcome& o = m_outcome;
  const std::size_t bad_block = std::size_t(m_global.failure % long(dist.blocks()));
  parallel::collectively([&] {
    if (!o.failed || dist.local[std::size_t(o.block)] != bad_block) return;
    const std::array<int, 3> c = m_set.block_cell(bad_block, o.bad.cell);
    throw RunError(fmt::format(
        "{}: cell ({}, {}, {}): step {}: {} became {} ({}); the checkpoint of step {} is kept in {}{}",
        m_set.labels[bad_block], c[0], c[1], c[2], m_step, equation_name(o.bad.equation), o.bad.value,
        o.bad.equation == 5 ? "negative pressure"
                            : (std::isfinite(o.bad.value) ? "negative density" : "not finite"),
        st.steps_done, m_ckpt.string(),
        m_auto_cfl ? fmt::format("; the step failed at CFL {:.3g} of the automatic CFL control, and a "
                                 "further cut would pass its floor cfl_min = {:.3g}: lower `cfl` (the "
                                 "start) or `cfl_min`, try limiter = \"first_order\" for the start, or "
                                 "check the free stream and boundary conditions",
                                 st.cfl, m_cfg.time.cfl_control.min)
                   : std::string()));
  });
}

StepEnd FlowRunner::record() {
  flow::StepState& st = m_run.state;
  std::vector<ResidualRow>& history = m_run.history;
  const std::array<double, 5>& l2 = m_global.l2;
  if (!m_have_first) {
    m_run.first_l2 = l2;
    m_have_first = true;
  }
  if (m_auto_cfl)
    st.cfl = flow::cfl_after_good_step(m_cfl_rules, st.cfl, total(l2),
                                       history.empty() ? 0.0 : total(history.back().l2));
  history.push_back({m_step, st.time, l2});
  // Every step's row reaches the file at once (tail -f); a failure to write stops every rank.
  if (m_framed) {
    m_run.previous_bodies = m_run.bodies;  // the poses the step started from
    keep_frame(m_frame);                   // the step's frame into the run state (checkpoints)
  }
  const std::vector<flow::WallLoads> loads = body_loads();
  if (!loads.empty()) {
    m_res.load_times.push_back(st.time);
    m_res.body_loads.push_back(loads);
  }
  parallel::collectively([&] {
    if (!m_root) return;
    write_residual_row(m_csv, history.back(), m_run.first_l2, m_cfg.scales);
    m_csv.flush();
    for (std::size_t b = 0; b < loads.size(); ++b) {
      m_loads[b].write(m_step, st.time, loads[b], m_frame.in_c[b].pose.R);
      m_loads[b].flush();
    }
    if (m_overset) {
      m_overset->record(m_set, m_step, st.time);
      m_overset->flush();
    }
  });
  const double t0 = total(m_run.first_l2);
  m_res.residual_drop = total(l2) / (t0 > 0.0 ? t0 : 1.0);
  if (m_motion) {
    // The motion's histories and stop conditions; every rank holds the same loads and motion.
    const StepEnd e = m_motion->record(m_step, st.time, loads);
    if (e == StepEnd::stop) {
      m_motion_stop = true;
      return StepEnd::stop;
    }
    return st.steps_done >= m_cfg.time.steps || e == StepEnd::last ? StepEnd::last : StepEnd::go_on;
  }
  // Every rank holds the same norms, so every rank takes the same decision.
  m_converged =
      m_cfg.time.residual_orders > 0.0 && m_res.residual_drop <= std::pow(10.0, -m_cfg.time.residual_orders);
  if (m_converged) return StepEnd::stop;
  return st.steps_done >= m_cfg.time.steps ? StepEnd::last : StepEnd::go_on;
}

void FlowRunner::progress() const {
  ProgressInfo pi;
  pi.step = m_step;
  pi.total_steps = m_cfg.time.steps;
  pi.time = m_run.state.time;
  pi.residual = m_res.residual_drop;
  if (m_cfg.time.residual_orders > 0.0) pi.residual_target = std::pow(10.0, -m_cfg.time.residual_orders);
  pi.note = fmt::format("L2 {:.3e}", total(m_global.l2)) +
            (m_auto_cfl ? fmt::format(", CFL {:.3g}", m_ctl.cfl) : "");
  if (m_motion && m_motion->progress_note) pi.note = m_motion->progress_note() + "  " + pi.note;
  if (m_root) m_ctx.progress(pi);
}

// Slot: the wall-surface output with the loads' fields joins the fields here.
void FlowRunner::write_fields(long step) {
  const auto t0 = clock::now();
  const std::filesystem::path& dir = m_ctx.output_dir;
  const std::string& stem = m_cfg.output.stem;
  const double time = m_run.state.time;
  const Vec3 v_inf = flow::velocity_of(m_w_inf);
  // Ghost primitives for output and probes. With overset grids the evaluation refills the receivers, and
  // a fill is not idempotent where donor stencils hold receivers: the state the run goes on from (and
  // the checkpoint that follows) must not depend on whether this step wrote fields, so Q is put back.
  std::vector<LargeVector<double>> kept;
  if (m_overset)
    for (const flow::FlowBlock& fb : m_set.local) kept.push_back(fb.q.storage());
  flow::evaluate_residual(m_set.local, m_set.halos, m_num, m_w_inf, overset_fill());
  if (m_cfg.output.vtk)
    write_flow_vtk(dir, stem, step, m_set, m_gamma, m_frame_velocity, time, m_ctx.record_output);
  if (m_cfg.output.cgns)
    write_flow_cgns(dir, stem, step, m_set, m_gamma, m_frame_velocity, time, m_ctx.record_output);
  if (m_cfg.output.plot3d)
    write_flow_plot3d(dir, stem, step, m_set, m_gamma, v_inf, m_frame_velocity, time, m_ctx.record_output,
                      m_cfg.overset.enabled);
  const std::filesystem::path wall_file = dir / fmt::format("wall_surface_{:06d}.csv", step);
  parallel::collectively([&] { m_ctx.record_output(wall_file); });
  write_wall_surface(wall_file, m_set, m_gamma, v_inf, m_frame_velocity);
  {
    // The wall surface for ParaView: cp against the free stream relative to frame C.
    const Vec3 rel = v_inf - (m_framed ? m_frame.velocity : Vec3{});
    const double q_ref = dot(rel, rel) > 0.0 ? 0.5 * dot(rel, rel) : 0.5;
    write_flow_surface(dir, stem, step, m_set, m_gamma, 1.0 / m_gamma, q_ref, time, m_ctx.record_output);
  }
  for (std::size_t p = 0; p < m_cfg.output.probes.size(); ++p) {
    const ProbeConfig& pc = m_cfg.output.probes[p];
    const std::string name = pc.name.empty() ? fmt::format("probe{}", p + 1) : pc.name;
    const std::filesystem::path file = dir / fmt::format("{}_{:06d}.csv", name, step);
    parallel::collectively([&] { m_ctx.record_output(file); });
    write_probe(file, pc.start, pc.end, pc.count, m_set, m_gamma, m_frame_velocity);
  }
  for (std::size_t b = 0; b < kept.size(); ++b) m_set.local[b].q.storage() = std::move(kept[b]);
  m_res.output_seconds += std::chrono::duration<double>(clock::now() - t0).count();
}

// After a failed step the last good level is (q_n, q_nm1); after a good one it is (q, q_n).
GoodCheckpoint FlowRunner::checkpoint(CheckpointLevel level, const std::string& stop_reason) {
  parallel::collectively([&] {
    if (!m_root) return;
    m_csv.sync();
    for (LoadsHistory& h : m_loads) h.sync();
  });
  if (m_motion) {
    m_motion->sync();
    // After a failed step the motion is back at the step's start already (undo), like m_run.
    m_run.motion_state = m_motion->save();
  }
  m_meta.stop_reason = stop_reason;
  write_checkpoint(m_ckpt, m_set, m_run, m_meta, level == CheckpointLevel::last_good);
  return {m_ckpt, m_run.state.steps_done};
}

std::string FlowRunner::finish() {
  const long steps = m_run.state.steps_done;
  if (m_motion) {
    m_res.stop_reason = m_motion->stop_reason();
    if (m_res.stop_reason.empty())
      m_res.stop_reason = fmt::format("step limit reached after {} steps", steps);
    return m_motion_stop ? "stopped" : "steps";
  }
  const double orders = m_res.residual_drop > 0.0 ? -std::log10(m_res.residual_drop) : 0.0;
  if (m_converged) {
    m_res.stop_reason = fmt::format("converged: the residual dropped {:.2f} orders (target {}) in {} steps",
                                    orders, m_cfg.time.residual_orders, steps);
  } else if (m_cfg.time.residual_orders > 0.0) {
    m_res.target_missed = true;
    m_res.stop_reason = fmt::format(
        "residual target missed: the residual dropped {:.2f} of {} orders in the {} steps allowed", orders,
        m_cfg.time.residual_orders, steps);
  } else {
    m_res.stop_reason = fmt::format("finished {} steps; the residual dropped {:.2f} orders", steps, orders);
  }
  return m_converged ? "converged" : "steps";
}

// The result and the run's last log lines.
void FlowRunner::conclude(const RunEnd& end) {
  const parallel::BlockDistribution& dist = m_set.distribution;
  if (end.interrupted_by != 0) {
    // SIGINT / SIGTERM: the step was done and kept (no field output: a restart goes on).
    m_res.interrupted_by = end.interrupted_by;
    m_res.stop_reason = fmt::format("interrupted by {} after step {}", signal_name(end.interrupted_by),
                                    m_run.state.steps_done);
  }
  m_res.steps = m_run.state.steps_done;
  m_res.time = m_run.state.time;
  m_res.first_l2 = m_run.first_l2;
  m_res.last_l2 = m_run.history.empty() ? m_run.first_l2 : m_run.history.back().l2;
  m_res.checkpoint = m_ckpt;
  m_res.distribution = dist;
  m_res.blocks.resize(dist.blocks());
  for (std::size_t i = 0; i < m_set.local.size(); ++i)
    m_res.blocks[dist.local[i]] = std::move(m_set.local[i]);
  m_res.times = sum_over_ranks(m_res.times);
  m_res.wall_seconds = std::chrono::duration<double>(clock::now() - m_start).count();
  const flow::PhaseTimes& t = m_res.times;
  const double solve =
      t.bcs + t.residual + t.jacobians + t.sweeps + t.update + t.motion + t.exchange + t.overset;
  m_res.us_per_cell_iteration = t.cell_iterations > 0 ? 1e6 * solve / double(t.cell_iterations) : 0.0;
  log::info(
      "phases ({} s{}): residual {:.3f}  jacobians {:.3f}  sweeps {:.3f}  boundary conditions {:.3f}  "
      "exchange {:.3f} ({:.1f} % halo share)  update {:.3f}  motion {:.3f}  output {:.3f}",
      dist.ranks > 1 ? "rank" : "wall", dist.ranks > 1 ? ", summed over ranks; output: rank 0" : "",
      t.residual, t.jacobians, t.sweeps, t.bcs, t.exchange, solve > 0.0 ? 100.0 * t.exchange / solve : 0.0,
      t.update, t.motion, m_res.output_seconds);
  log::info("{} steps, {} Newton sub-iterations, {:.3f} us per cell per sub-iteration, residual drop {:.3e}",
            m_res.steps, t.sub_iterations, m_res.us_per_cell_iteration, m_res.residual_drop);
  if (m_overset) log::info("{}", m_overset->summary(t.overset));
  const FlowTimeConfig& tc = m_cfg.time;
  if (tc.controls.update_limit > 0.0 ||
      std::any_of(tc.schedule.begin(), tc.schedule.end(),
                  [](const flow::ScheduleEntry& e) { return e.update_limit.value_or(0.0) > 0.0; }))
    log::info(
        "update limit (numerics.update_limit, or the schedule's): {} cell update(s) scaled down in {} "
        "sub-iterations",
        t.limited_updates, t.sub_iterations);
  if (m_cfg.time.controls.reuse.reuses())
    log::info(
        "implicit operators (operator_rebuild_every {}, operator_rebuild_on_stall {}): {} block "
        "operator(s) built, {} reused",
        m_cfg.time.controls.reuse.rebuild_every, m_cfg.time.controls.reuse.rebuild_on_stall,
        t.operator_builds, t.operator_reuses);
}

void FlowRunner::assemble_overset(double t, bool fresh) {
  std::vector<RigidTransform> poses;
  if (m_framed) {
    std::vector<RigidTransform> body_poses;
    for (const motion::BodyKinematics& k : m_frame.in_c) body_poses.push_back(k.pose);
    poses = piece_poses(m_set, m_block_body, body_poses);
  } else {
    poses = overset_poses(t);
  }
  m_overset->assemble(m_set, poses, m_gamma, fresh);
}

std::vector<RigidTransform> FlowRunner::overset_poses(double t) const {
  std::vector<RigidTransform> poses;
  if (m_framed) {
    std::vector<RigidTransform> body_poses;
    for (const motion::BodyKinematics& k : frame_state(m_cfg.frame, m_cfg.bodies, t).in_c)
      body_poses.push_back(k.pose);
    return piece_poses(m_set, m_block_body, body_poses);
  }
  for (const grid::BlockPiece& pc : m_set.pieces)
    poses.push_back(flow::pose_of(m_cfg.blocks[std::size_t(pc.parent)].motion, t).pose);
  return poses;
}

std::vector<flow::GridPose> FlowRunner::frame_at(double t) {
  FrameState fs = frame_state(m_cfg.frame, m_cfg.bodies, t);
  std::vector<flow::GridPose> poses = grid_poses(m_set, m_block_body, fs);
  m_frame = std::move(fs);
  return poses;
}

void FlowRunner::keep_frame(FrameState fs) {
  m_run.frame_offset = fs.offset;
  m_run.frame_velocity = fs.velocity;
  m_run.bodies = fs.in_c;
  m_frame_velocity.assign(m_set.local.size(), fs.velocity);
  m_frame = std::move(fs);
}

// Collective. The pressure loads of every body on the state just reached: ghosts and wall-face fluxes of
// that state first (flow::evaluate_wall_fluxes: a residual evaluation's, on the wall faces alone), then the
// force the numerical flux carries through each wall face (flow::WallPressure::wall_flux: the discrete
// momentum balance's own, whose drag on a closed body in subsonic flow converges to zero; the wall cell's
// state does not), about each body's reference point.
std::vector<flow::WallLoads> FlowRunner::body_loads() {
  if (m_cfg.bodies.empty()) return {};
  const auto t0 = clock::now();
  flow::evaluate_wall_fluxes(m_set.local, m_set.halos, m_num, m_w_inf, overset_fill());
  std::vector<Vec3> points;
  for (std::size_t b = 0; b < m_cfg.bodies.size(); ++b)
    points.push_back(m_frame.reference_point(m_cfg.bodies, b));
  std::vector<flow::WallLoads> loads =
      // About the far field's pressure (1 / gamma but in a free flight through the 1976 atmosphere): a
      // closed body's loads do not depend on it, an open one's (a fin on its root) do.
      reduce_body_loads(m_set, m_cfg.bodies.size(), m_w_inf[4], points, flow::WallPressure::wall_flux);
  m_res.loads_seconds += std::chrono::duration<double>(clock::now() - t0).count();
  return loads;
}

void FlowRunner::start_from(const std::filesystem::path& file) {
  const parallel::BlockDistribution& dist = m_set.distribution;
  std::vector<flow::FlowBlock>& blocks = m_set.local;
  parallel::collectively([&] {
    FlowCheckpoint cp =
        read_flow_checkpoint(file, [&](std::size_t b) { return b < dist.blocks() && dist.owns(b); });
    if (cp.q.size() != dist.blocks())
      throw InputError(
          fmt::format("{}: holds {} block piece(s), the case has {}: not a solution on these grids",
                      file.string(), cp.q.size(), dist.blocks()));
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const std::size_t b = dist.local[i];
      if (cp.q[b].size() != blocks[i].q.storage().size() ||
          cp.q_prev[b].size() != blocks[i].q.storage().size())
        throw InputError(
            fmt::format("{}: block piece {} has another size than in the case: not a solution on "
                        "these grids",
                        file.string(), b + 1));
      blocks[i].q.storage().assign(cp.q[b].begin(), cp.q[b].end());
      blocks[i].q_n.storage().assign(cp.q_prev[b].begin(), cp.q_prev[b].end());
    }
    // BDF2 goes on from the solution's two levels, with its last time step.
    m_run.state.have_previous = cp.run.state.have_previous;
    m_run.state.dt_previous = cp.run.state.dt_previous;
  });
  log::info("starting from the solution in {} (step {} of its run)", file.string(), m_run.state.steps_done);
}

flow::StepOutcome FlowRunner::step_with_motion(std::span<const flow::GridPose> poses) {
  flow::StepState& st = m_run.state;
  const flow::StepPlan plan =
      flow::begin_step(m_set.local, poses, m_cfg.time.integrator, m_ctl, st, m_res.times);
  flow::StepOutcome out;
  for (int m = 0; m < m_ctl.newton; ++m) {
    if (!flow::newton_sub_iteration(m_set.local, m_set.halos, m_num, plan, m_w_inf, m, out, m_res.times,
                                    overset_fill(), &m_reuse))
      return out;
    if (m + 1 == m_ctl.newton) break;
    // The loads of this iterate move the bodies again over the step; the grids follow (the overset
    // stencils of the step's assembly are kept: the poses move by the correction only).
    m_frame = m_motion->sub_iterate(m, body_loads());
    flow::set_grid_poses(m_set.local, grid_poses(m_set, m_block_body, m_frame), m_res.times);
  }
  flow::end_step(plan, st);
  return out;
}

// The result is moved out (the runner ends with the call): a copy held every block twice at the end of
// the run, the process's peak (3.0 against 1.8 GB at 10^6 cells, bench/memory).
FlowResult FlowRunner::run() {
  report_balance();
  if (!m_ctx.restart_from.empty() && restart()) return std::move(m_res);
  if (m_ctx.restart_from.empty() && !m_initial_solution.empty()) start_from(m_initial_solution);
  conclude(run_loop(schedule(), driver()));
  return std::move(m_res);
}

}  // namespace

FlowResult run_flow(const FlowConfig& cfg, const RunContext& ctx, const FlowMotionHooks* motion,
                    const std::filesystem::path& initial_solution) {
  return FlowRunner(cfg, ctx, motion, initial_solution).run();
}

namespace {

std::string vec(const Vec3& v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z); }

std::string describe_motion(const motion::PoseSource& source) {
  if (std::holds_alternative<motion::FixedPose>(source)) return "fixed";
  if (const auto* c = std::get_if<motion::ConstantRateMotion>(&source))
    return fmt::format("constant velocity {}, rotation {} rad per unit time about {} through {}",
                       vec(c->velocity), norm(c->omega),
                       vec(norm(c->omega) > 0.0 ? c->omega / norm(c->omega) : Vec3{}), vec(c->point));
  if (const auto* o = std::get_if<motion::OscillationMotion>(&source)) {
    std::string s = fmt::format("oscillation at omega {:.6g} rad per unit time (period {:.6g})", o->frequency,
                                2.0 * M_PI / o->frequency);
    if (o->amplitude != 0.0 || o->mean_angle != 0.0)
      s += fmt::format(", pitch {:.4g} deg + {:.4g} deg sin(omega t + {:.4g} deg) about {} through {}",
                       o->mean_angle * 180.0 / M_PI, o->amplitude * 180.0 / M_PI, o->phase * 180.0 / M_PI,
                       vec(o->axis), vec(o->point));
    if (o->plunge_amplitude != 0.0)
      s += fmt::format(", plunge {:.6g} sin(omega t + {:.4g} deg) along {}", o->plunge_amplitude,
                       o->plunge_phase * 180.0 / M_PI, vec(o->plunge_direction));
    return s;
  }
  const auto& t = std::get<motion::PoseTable>(source);
  return fmt::format("pose table of {} rows, t = {:.6g} to {:.6g}", t.time.size(), t.time.front(),
                     t.time.back());
}

}  // namespace

std::string describe_frame_and_bodies(const FlowConfig& cfg) {
  std::string s;
  if (cfg.frame.follow_body >= 0)
    s += fmt::format(
        "frame C: pinned to body '{}' (V_C is its reference point's velocity; the background holds "
        "still)\n",
        cfg.bodies[std::size_t(cfg.frame.follow_body)].name);
  else if (norm(cfg.frame.velocity) > 0.0)
    s += fmt::format("frame C: V_C = {} (the background's grid speed)\n", vec(cfg.frame.velocity));
  else if (!cfg.bodies.empty())
    s += "frame C: the inertial frame (translating mode: bodies move through the background)\n";
  for (std::size_t b = 0; b < cfg.bodies.size(); ++b) {
    const FlowBodyConfig& body = cfg.bodies[b];
    std::string blocks;
    for (const int k : body.blocks) blocks += fmt::format("{}{}", blocks.empty() ? "" : ", ", k + 1);
    s += fmt::format("body {} '{}': blocks {}; {}; loads about {}, S_ref {:.6g}, L_ref {:.6g}\n", b + 1,
                     body.name, blocks, describe_motion(body.motion), vec(body.reference_point),
                     body.reference_area, body.reference_length);
  }
  return s;
}

std::string summarize(const FlowConfig& cfg) {
  const FlowFreestream& fs = cfg.freestream;
  std::string s = fmt::format("flow case '{}': Mach {}, alpha {:.4g} deg, beta {:.4g} deg, gamma {}\n",
                              cfg.title, fs.mach, fs.alpha * 180.0 / M_PI, fs.beta * 180.0 / M_PI, fs.gamma);
  if (const ReferenceScales& r = cfg.scales; r.dimensional) {
    const double v = fs.mach * r.velocity();
    s += fmt::format(
        "scales: rho_inf {:.6g} kg/m^3, a_inf {:.6g} m/s, p_inf {:.6g} Pa, T_inf {:.6g} K, L_ref {:.6g} m, "
        "q_inf {:.6g} Pa, free-stream velocity {:.6g} m/s, time unit L_ref/a_inf {:.6g} s; grid unit "
        "{:.6g} m (x* = {:.6g} x)\n",
        r.density, r.speed_of_sound, r.pressure() / fs.gamma, r.temperature, r.length,
        0.5 * r.density * v * v, v, r.time(), cfg.grid_scale * r.length, cfg.grid_scale);
  }
  // Only the settings that apply: local time steps by CFL in a steady run, a fixed dt otherwise.
  const flow::StepControls& c = cfg.time.controls;
  const bool steady = cfg.time.integrator == flow::Integrator::steady;
  s += fmt::format("numerics: {} flux, {} reconstruction, {}", name_of(cfg.numerics.scheme),
                   name_of(cfg.numerics.limiter), name_of(cfg.time.integrator));
  s += steady ? fmt::format(" (local time steps), CFL {}", c.cfl) : fmt::format(", dt {}", c.dt);
  if (!steady && cfg.scales.dimensional) s += fmt::format(" ({:.6g} s)", c.dt * cfg.scales.time());
  if (steady && cfg.time.cfl_control.enabled) {
    const flow::CflSettings& a = cfg.time.cfl_control;
    const bool scheduled = std::any_of(cfg.time.schedule.begin(), cfg.time.schedule.end(),
                                       [](const flow::ScheduleEntry& e) { return bool(e.cfl); });
    s += fmt::format(
        " with automatic control (x{} while the residual falls, up to {}; x{} and the step "
        "redone after a non-physical update; floor {})",
        a.growth, scheduled ? std::string("the schedule's CFL") : fmt::format("{}", a.max), a.cut, a.min);
  }
  s += fmt::format("; {} Newton x {} sweeps; {} steps", c.newton, c.inner, cfg.time.steps);
  if (cfg.time.residual_orders > 0.0)
    s += fmt::format(" or {} orders of residual drop", cfg.time.residual_orders);
  if (!cfg.time.schedule.empty()) s += fmt::format("; {} schedule entries", cfg.time.schedule.size());
  s += "\n";
  const Vec5 w = freestream_state(fs);
  const Vec3 air{w[1], w[2], w[3]};  // in free-stream sound speeds: its length is the Mach number
  // The deck has checked every grid; only their sizes and names are wanted here.
  std::vector<grid::StructuredBlock> grids;
  std::vector<grid::BlockInterface> from_files;
  try {
    grids = make_grids(cfg, &from_files);
  } catch (const std::exception&) {
  }
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    const FlowBlockConfig& bc = cfg.blocks[b];
    std::optional<std::array<int, 3>> n;
    std::string name;
    if (b < grids.size()) {
      n = grids[b].cells();
      // A file's blocks are named by the file (below); a generator's by the deck.
      if (bc.source != BlockSource::plot3d && bc.source != BlockSource::cgns) name = grids[b].name();
    }
    s += fmt::format("block {}: {}", b + 1, name_of(bc.source));
    if (!name.empty()) s += fmt::format(" '{}'", name);
    if (bc.source == BlockSource::plot3d)
      s += fmt::format(" {} block {}", bc.plot3d_file.string(), bc.plot3d_block);
    if (bc.source == BlockSource::cgns) s += fmt::format(" {} zone {}", bc.cgns_file.string(), bc.cgns_zone);
    if (n) s += fmt::format(" {} x {} x {} cells", (*n)[0], (*n)[1], (*n)[2]);
    s += fmt::format(", {} boundary regions", bc.boundaries.size());
    const bool moves = norm(bc.motion.velocity) > 0 || bc.motion.rotates();
    if (norm(bc.motion.velocity) > 0)
      s += fmt::format(", grid speed ({}, {}, {})", bc.motion.velocity.x, bc.motion.velocity.y,
                       bc.motion.velocity.z);
    if (bc.motion.rotates()) s += fmt::format(", rotating at {} rad per unit time", norm(bc.motion.omega));
    // What the block's cells see: the air relative to the grid (at the rotation axis when it turns).
    if (moves)
      s += fmt::format(", Mach {:.4g} relative to the grid{}", norm(air - bc.motion.velocity),
                       bc.motion.rotates() ? " at its axis" : "");
    s += "\n";
  }
  {
    const FlowConnectivityConfig& conn = cfg.connectivity;
    s += fmt::format("connectivity: {} deck interface(s), automatic {}", conn.interfaces.size(),
                     conn.automatic ? fmt::format("(tolerance {:.3g})", conn.tolerance) : std::string("off"));
    if (grids.size() == cfg.blocks.size()) {
      try {
        s +=
            fmt::format(", {} interface patch(es) in all", connect_blocks(cfg, grids, from_files).size() / 2);
      } catch (const std::exception&) {
      }
      std::vector<std::array<int, 3>> cells;
      for (const grid::StructuredBlock& g : grids) cells.push_back(g.cells());
      if (conn.max_piece_cells > 0)
        s += fmt::format("; blocks split into {} piece(s) of at most {} cells",
                         grid::split_blocks(cells, conn.max_piece_cells).size(), conn.max_piece_cells);
    }
    s += fmt::format("; {} Gauss-Seidel sweeps\n", name_of(cfg.numerics.smoother));
  }
  s += describe_frame_and_bodies(cfg);
  s += describe_overset(cfg);
  s += fmt::format("output: {}{}{}{} probes, to '{}_*'\n", cfg.output.vtk ? "VTK, " : "",
                   cfg.output.cgns ? "CGNS, " : "", cfg.output.plot3d ? "Plot3D q, " : "",
                   cfg.output.probes.size(), cfg.output.stem);
  return s;
}

}  // namespace freeflight::coupling
