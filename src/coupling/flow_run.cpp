#include "coupling/flow_run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "coupling/flow_checkpoint.hpp"
#include "coupling/flow_output.hpp"
#include "flow/gas.hpp"
#include "grid/metrics.hpp"
#include "grid/plot3d.hpp"
#include "io/csv_table.hpp"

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

std::vector<std::string> residual_columns() {
  std::vector<std::string> c = {"step", "time"};
  for (const char* e : {"mass", "xmom", "ymom", "zmom", "energy"}) c.push_back(fmt::format("l2_{}", e));
  for (const char* e : {"mass", "xmom", "ymom", "zmom", "energy"}) c.push_back(fmt::format("l2_{}_norm", e));
  c.push_back("l2_norm");
  return c;
}

void write_residual_row(io::CsvTable& csv, const ResidualRow& r, const std::array<double, 5>& first) {
  std::vector<double> row = {double(r.step), r.time};
  for (double v : r.l2) row.push_back(v);
  // An equation whose first residual is exactly zero (a 2-D case's z-momentum) is normalised by 1.
  for (int c = 0; c < 5; ++c) row.push_back(r.l2[c] / (first[c] > 0.0 ? first[c] : 1.0));
  const double t0 = total(first);
  row.push_back(total(r.l2) / (t0 > 0.0 ? t0 : 1.0));
  csv.row(row);
}

FlowCheckpoint make_checkpoint(const std::vector<flow::FlowBlock>& blocks, const flow::StepState& st,
                               const std::array<double, 5>& first, const std::vector<ResidualRow>& hist,
                               bool from_previous_level) {
  FlowCheckpoint cp;
  cp.state = st;
  cp.first_l2 = first;
  cp.history = hist;
  for (const flow::FlowBlock& fb : blocks) {
    // After a failed step the last good level is (q_n, q_nm1); after a good one it is (q, q_n).
    cp.q.push_back(from_previous_level ? fb.q_n.storage() : fb.q.storage());
    cp.q_prev.push_back(from_previous_level ? fb.q_nm1.storage() : fb.q_n.storage());
  }
  return cp;
}

}  // namespace

Vec5 freestream_state(const FlowFreestream& fs) {
  return flow::freestream_primitive(fs.mach, fs.alpha, fs.beta, fs.gamma);
}

std::vector<flow::FlowBlock> build_flow_blocks(const FlowConfig& cfg) {
  std::vector<flow::FlowBlock> blocks(cfg.blocks.size());
  const Vec5 w_inf = freestream_state(cfg.freestream);
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    const FlowBlockConfig& bc = cfg.blocks[b];
    flow::FlowBlock& fb = blocks[b];
    switch (bc.source) {
      case BlockSource::box:
        fb.grid = grid::make_box(bc.box);
        break;
      case BlockSource::ramp:
        fb.grid = grid::make_ramp(bc.ramp);
        break;
      case BlockSource::wavy_box:
        fb.grid = grid::make_wavy_box(bc.wavy);
        break;
      case BlockSource::plot3d: {
        std::vector<grid::StructuredBlock> all = grid::read_plot3d_grid(bc.plot3d_file, int(b));
        if (bc.plot3d_block < 1 || bc.plot3d_block > int(all.size()))
          throw InputError(fmt::format("{}: has {} block(s), block {} was asked for", bc.plot3d_file.string(),
                                       all.size(), bc.plot3d_block));
        fb.grid = std::move(all[std::size_t(bc.plot3d_block - 1)]);
        break;
      }
    }
    fb.grid.set_index(int(b));
    grid::validate_geometry(fb.grid, grid::compute_metrics(fb.grid));
    fb.boundaries = bc.boundaries;
    fb.motion = bc.motion;
    flow::initialise_block(fb, w_inf, cfg.freestream.gamma);
  }
  return blocks;
}

FlowResult run_flow(const FlowConfig& cfg, const RunContext& ctx) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  const double gamma = cfg.freestream.gamma;
  const Vec5 w_inf = freestream_state(cfg.freestream);
  flow::Numerics num = cfg.numerics;
  num.flux.gamma = gamma;

  FlowResult res;
  res.blocks = build_flow_blocks(cfg);
  std::vector<flow::FlowBlock>& blocks = res.blocks;
  flow::StepState st;
  std::array<double, 5> first{0, 0, 0, 0, 0};
  std::vector<ResidualRow> history;
  bool have_first = false;

  if (!ctx.restart_from.empty()) {
    FlowCheckpoint cp = read_flow_checkpoint(ctx.restart_from);
    if (cp.q.size() != blocks.size())
      throw InputError(fmt::format("{}: holds {} block(s), the case has {}", ctx.restart_from.string(),
                                   cp.q.size(), blocks.size()));
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (cp.q[b].size() != blocks[b].q.storage().size() ||
          cp.q_prev[b].size() != blocks[b].q.storage().size())
        throw InputError(
            fmt::format("{}: block {} has another size than in the case", ctx.restart_from.string(), b + 1));
      blocks[b].q.storage() = cp.q[b];
      blocks[b].q_n.storage() = cp.q_prev[b];
    }
    st = cp.state;
    first = cp.first_l2;
    history = cp.history;
    have_first = !history.empty();
    for (flow::FlowBlock& fb : blocks)
      if (fb.motion.rotates())
        flow::update_grid_motion(fb.motion, st.time, fb.vertices0, fb.grid, fb.metrics, fb.gflux,
                                 fb.grid_velocity);
    log::info("restarting from {} at step {} (t = {})", ctx.restart_from.string(), st.steps_done, st.time);
  }

  const std::filesystem::path& dir = ctx.output_dir;
  const std::filesystem::path ckpt = dir / (cfg.output.stem + ".checkpoint");
  io::CsvTable csv(dir / "residuals.csv", residual_columns());
  for (const ResidualRow& r : history) write_residual_row(csv, r, first);

  auto write_fields = [&](long step) {
    const auto t0 = clock::now();
    flow::evaluate_residual(blocks, num, w_inf);  // ghost primitives for output and probes
    if (cfg.output.vtk) write_flow_vtk(dir, cfg.output.stem, step, blocks, gamma, st.time);
    if (cfg.output.plot3d)
      write_flow_plot3d(dir, cfg.output.stem, step, blocks, gamma, cfg.freestream.mach, cfg.freestream.alpha,
                        st.time);
    for (std::size_t p = 0; p < cfg.output.probes.size(); ++p) {
      const ProbeConfig& pc = cfg.output.probes[p];
      const std::string name = pc.name.empty() ? fmt::format("probe{}", p + 1) : pc.name;
      write_probe(dir / fmt::format("{}_{:06d}.csv", name, step), pc.start, pc.end, pc.count, blocks, gamma);
    }
    res.output_seconds += std::chrono::duration<double>(clock::now() - t0).count();
  };

  const flow::StepControls base = cfg.time.controls;
  while (st.steps_done < cfg.time.steps) {
    const long step = st.steps_done + 1;
    const flow::StepControls ctl = flow::controls_at(base, cfg.time.schedule, step);
    const flow::StepOutcome o =
        flow::advance_step(blocks, num, cfg.time.integrator, ctl, w_inf, st, res.times);
    if (o.failed) {
      write_flow_checkpoint(ckpt, make_checkpoint(blocks, st, first, history, true));
      const flow::FlowBlock& fb = blocks[std::size_t(o.block)];
      const auto& c = o.bad.cell;
      throw RunError(fmt::format(
          "{}: cell ({}, {}, {}): step {}: {} became {} ({}); the checkpoint of step {} is kept in {}",
          grid::describe(fb.grid), c[0] + 1, c[1] + 1, c[2] + 1, step, equation_name(o.bad.equation),
          o.bad.value,
          o.bad.equation == 5 ? "negative pressure"
                              : (std::isfinite(o.bad.value) ? "negative density" : "not finite"),
          st.steps_done, ckpt.string()));
    }
    if (!have_first) {
      first = o.l2;
      have_first = true;
    }
    history.push_back({step, st.time, o.l2});
    write_residual_row(csv, history.back(), first);
    const double t0 = total(first);
    const double drop = total(o.l2) / (t0 > 0.0 ? t0 : 1.0);
    res.residual_drop = drop;

    ProgressInfo pi;
    pi.step = step;
    pi.total_steps = cfg.time.steps;
    pi.time = st.time;
    pi.residual = drop;
    pi.note = fmt::format("L2 {:.3e}", total(o.l2));
    ctx.progress(pi);

    const bool converged =
        cfg.time.residual_orders > 0.0 && drop <= std::pow(10.0, -cfg.time.residual_orders);
    const bool last = converged || st.steps_done >= cfg.time.steps;
    if (!last && (std::find(cfg.output.at_steps.begin(), cfg.output.at_steps.end(), step) !=
                      cfg.output.at_steps.end() ||
                  (cfg.output.every > 0 && step % cfg.output.every == 0)))
      write_fields(step);
    if (!last && cfg.output.checkpoint_every > 0 && step % cfg.output.checkpoint_every == 0) {
      csv.flush();
      write_flow_checkpoint(ckpt, make_checkpoint(blocks, st, first, history, false));
    }
    if (converged) {
      log::info("residual dropped {:.2f} orders at step {}", -std::log10(drop), step);
      break;
    }
  }
  csv.flush();
  write_fields(st.steps_done);
  write_flow_checkpoint(ckpt, make_checkpoint(blocks, st, first, history, false));

  res.steps = st.steps_done;
  res.time = st.time;
  res.first_l2 = first;
  res.last_l2 = history.empty() ? first : history.back().l2;
  res.checkpoint = ckpt;
  res.wall_seconds = std::chrono::duration<double>(clock::now() - t_start).count();
  const flow::PhaseTimes& t = res.times;
  const double solve = t.bcs + t.residual + t.jacobians + t.sweeps + t.update + t.motion;
  res.us_per_cell_iteration = t.cell_iterations > 0 ? 1e6 * solve / double(t.cell_iterations) : 0.0;
  log::info(
      "phases (wall s): residual {:.3f}  jacobians {:.3f}  sweeps {:.3f}  boundary conditions {:.3f}  "
      "update {:.3f}  motion {:.3f}  output {:.3f}",
      t.residual, t.jacobians, t.sweeps, t.bcs, t.update, t.motion, res.output_seconds);
  log::info("{} steps, {} Newton sub-iterations, {:.3f} us per cell per sub-iteration, residual drop {:.3e}",
            res.steps, t.sub_iterations, res.us_per_cell_iteration, res.residual_drop);
  return res;
}

std::string summarize(const FlowConfig& cfg) {
  std::string s = fmt::format("flow case '{}': Mach {}, alpha {:.4g} deg, beta {:.4g} deg, gamma {}\n",
                              cfg.title, cfg.freestream.mach, cfg.freestream.alpha * 180.0 / M_PI,
                              cfg.freestream.beta * 180.0 / M_PI, cfg.freestream.gamma);
  static const char* integ[] = {"steady (local time steps)", "backward Euler", "BDF2"};
  static const char* scheme[] = {"Roe", "Steger-Warming"};
  static const char* lim[] = {"first order", "minmod", "van Albada"};
  s += fmt::format("numerics: {} flux, {} MUSCL, {}; {} steps, dt {}, CFL {}, {} Newton x {} sweeps\n",
                   scheme[int(cfg.numerics.scheme)], lim[int(cfg.numerics.limiter)],
                   integ[int(cfg.time.integrator)], cfg.time.steps, cfg.time.controls.dt,
                   cfg.time.controls.cfl, cfg.time.controls.newton, cfg.time.controls.inner);
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    const FlowBlockConfig& bc = cfg.blocks[b];
    static const char* src[] = {"box", "ramp", "wavy box", "plot3d"};
    std::array<int, 3> n{0, 0, 0};
    switch (bc.source) {
      case BlockSource::box:
        n = bc.box.cells;
        break;
      case BlockSource::ramp:
        n = bc.ramp.cells;
        break;
      case BlockSource::wavy_box:
        n = bc.wavy.cells;
        break;
      case BlockSource::plot3d:
        break;
    }
    s += fmt::format("block {}: {}", b + 1, src[int(bc.source)]);
    if (bc.source == BlockSource::plot3d)
      s += fmt::format(" {} block {}", bc.plot3d_file.string(), bc.plot3d_block);
    else
      s += fmt::format(" {} x {} x {} cells", n[0], n[1], n[2]);
    s += fmt::format(", {} boundary regions", bc.boundaries.size());
    if (norm(bc.motion.velocity) > 0)
      s += fmt::format(", grid speed ({}, {}, {})", bc.motion.velocity.x, bc.motion.velocity.y,
                       bc.motion.velocity.z);
    if (bc.motion.rotates()) s += fmt::format(", rotating at {} rad per unit time", norm(bc.motion.omega));
    s += "\n";
  }
  s += fmt::format("output: {}{}{} probes, to '{}_*'\n", cfg.output.vtk ? "VTK, " : "",
                   cfg.output.plot3d ? "Plot3D q, " : "", cfg.output.probes.size(), cfg.output.stem);
  return s;
}

}  // namespace freeflight::coupling
