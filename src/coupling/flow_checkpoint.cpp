#include "coupling/flow_checkpoint.hpp"

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <span>
#include <string>

#include "core/error.hpp"
#include "core/output_file.hpp"
#include "parallel/block_gather.hpp"
#include "parallel/collective_error.hpp"

namespace freeflight::coupling {

namespace {

constexpr std::uint64_t max_blocks = 100000;

void write_run_state(ByteWriter& w, CheckpointMeta meta, const FlowRunState& run, std::size_t blocks) {
  meta.step = run.state.steps_done;
  meta.time = run.state.time;
  write_meta(w, meta);
  w.value<std::int32_t>(run.state.have_previous ? 1 : 0);
  w.value<double>(run.state.dt_previous);
  w.value<double>(run.state.cfl);
  for (double v : run.first_l2) w.value<double>(v);
  w.value<std::uint64_t>(run.history.size());
  for (const ResidualRow& r : run.history) {
    w.value<std::int64_t>(r.step);
    w.value<double>(r.time);
    for (double v : r.l2) w.value<double>(v);
  }
  w.value<std::uint64_t>(blocks);
}

}  // namespace

std::vector<std::filesystem::path> flow_checkpoint_files(const std::filesystem::path& file) {
  return {file, temporary_of(file), previous_of(file)};
}

void write_flow_checkpoint(const std::filesystem::path& file, const FlowCheckpoint& cp) {
  ByteWriter w;
  write_run_state(w, cp.meta, cp.run, cp.q.size());
  for (std::size_t b = 0; b < cp.q.size(); ++b) {
    w.doubles(cp.q[b]);
    w.doubles(cp.q_prev[b]);
  }
  write_checkpoint_file(file, CheckpointKind::flow, flow_checkpoint_version, w.buffer());
}

void write_flow_checkpoint(const std::filesystem::path& file, CheckpointMeta meta, const FlowRunState& run,
                           const parallel::BlockDistribution& d,
                           const std::function<std::vector<double>(std::size_t)>& levels) {
  ByteWriter w;  // rank 0's: the whole payload, then one write
  if (d.rank == 0) write_run_state(w, std::move(meta), run, d.blocks());
  parallel::gather_blocks_to_root(d, levels, [&](std::size_t, std::span<const double> both) {
    if (d.rank != 0) return;
    const std::size_t half = both.size() / 2;
    w.doubles(both.first(half));
    w.doubles(both.subspan(half));
  });
  parallel::collectively([&] {
    if (d.rank == 0) write_checkpoint_file(file, CheckpointKind::flow, flow_checkpoint_version, w.buffer());
  });
}

FlowCheckpoint read_flow_checkpoint(const std::filesystem::path& file,
                                    const std::function<bool(std::size_t)>& wanted) {
  const OpenedCheckpoint opened = open_checkpoint(file, CheckpointKind::flow, flow_checkpoint_version);
  ByteReader r(opened.payload, opened.file);
  FlowCheckpoint cp;
  cp.meta = read_meta(r);
  flow::StepState& st = cp.run.state;
  st.steps_done = long(cp.meta.step);
  st.time = cp.meta.time;
  st.have_previous = r.value<std::int32_t>() != 0;
  st.dt_previous = r.value<double>();
  st.cfl = r.value<double>();
  if (!std::isfinite(st.dt_previous) || st.dt_previous < 0.0 || !std::isfinite(st.cfl) || st.cfl < 0.0)
    r.corrupt(fmt::format("its previous time step {} or CFL {} is out of range", st.dt_previous, st.cfl));
  for (double& v : cp.run.first_l2) v = r.value<double>();
  // One residual row per step done, steps 1..n in order.
  const std::uint64_t nh = r.count(std::uint64_t(cp.meta.step), "the residual history length");
  cp.run.history.reserve(nh);
  for (std::uint64_t h = 0; h < nh; ++h) {
    ResidualRow row;
    row.step = long(r.value<std::int64_t>());
    row.time = r.value<double>();
    for (double& v : row.l2) v = r.value<double>();
    if (row.step != long(h) + 1 + long(cp.meta.step - std::int64_t(nh)))
      r.corrupt(fmt::format("its residual history has step {} at row {}", row.step, h + 1));
    cp.run.history.push_back(row);
  }
  const std::uint64_t nb = r.count(max_blocks, "the block count");
  cp.q.resize(nb);
  cp.q_prev.resize(nb);
  for (std::uint64_t b = 0; b < nb; ++b) {
    if (!wanted || wanted(b)) {
      cp.q[b] = r.doubles();
      cp.q_prev[b] = r.doubles();
    } else {
      r.skip_doubles();
      r.skip_doubles();
    }
  }
  if (!r.at_end()) r.corrupt("it has bytes after its last block");
  return cp;
}

}  // namespace freeflight::coupling
