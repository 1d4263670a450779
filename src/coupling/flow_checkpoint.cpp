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
constexpr std::uint64_t max_bodies = 100000;

void write_vec3(ByteWriter& w, const Vec3& v) {
  w.value<double>(v.x);
  w.value<double>(v.y);
  w.value<double>(v.z);
}

Vec3 read_vec3(ByteReader& r) {
  Vec3 v;
  v.x = r.value<double>();
  v.y = r.value<double>();
  v.z = r.value<double>();
  return v;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// R^T R = I within `tol` and det R > 0 (a proper rotation, not a reflection).
bool is_rotation(const Mat3& m, double tol) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (!std::isfinite(m(i, j))) return false;
      const double d = dot(m.column(i), m.column(j)) - (i == j ? 1.0 : 0.0);
      if (!(std::abs(d) <= tol)) return false;
    }
  return dot(m.column(0), cross(m.column(1), m.column(2))) > 0.0;
}

void write_bodies(ByteWriter& w, const std::vector<motion::BodyKinematics>& bodies) {
  w.value<std::uint64_t>(bodies.size());
  for (const motion::BodyKinematics& b : bodies) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) w.value<double>(b.pose.R(i, j));
    write_vec3(w, b.pose.t);
    write_vec3(w, b.velocity);
    write_vec3(w, b.omega);
  }
}

void write_frame_and_bodies(ByteWriter& w, const FlowRunState& run) {
  write_vec3(w, run.frame_offset);
  write_vec3(w, run.frame_velocity);
  write_bodies(w, run.bodies);
}

// Bodies are read one by one (no reservation): a count beyond the bytes left ends as "truncated".
std::vector<motion::BodyKinematics> read_bodies(ByteReader& r, const char* which) {
  std::vector<motion::BodyKinematics> bodies;
  const std::uint64_t n = r.count(max_bodies, "the body count");
  for (std::uint64_t b = 0; b < n; ++b) {
    motion::BodyKinematics k;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) k.pose.R(i, j) = r.value<double>();
    k.pose.t = read_vec3(r);
    k.velocity = read_vec3(r);
    k.omega = read_vec3(r);
    if (!is_rotation(k.pose.R, 1e-6))
      r.corrupt(fmt::format("{}body {}'s attitude is not a rotation", which, b + 1));
    if (!finite(k.pose.t) || !finite(k.velocity) || !finite(k.omega))
      r.corrupt(fmt::format("{}body {}'s position or velocity is not finite", which, b + 1));
    bodies.push_back(k);
  }
  return bodies;
}

void read_frame_and_bodies(ByteReader& r, FlowRunState& run) {
  run.frame_offset = read_vec3(r);
  run.frame_velocity = read_vec3(r);
  if (!finite(run.frame_offset) || !finite(run.frame_velocity))
    r.corrupt("its frame offset or velocity is not finite");
  run.bodies = read_bodies(r, "");
}

// Version 4: the bodies' poses of the step before (the fresh cells' earlier stencils) and the motion's
// own state (a free flight's 6-DOF), both empty in a run with pose sources.
void write_motion(ByteWriter& w, const FlowRunState& run) {
  write_bodies(w, run.previous_bodies);
  w.doubles(run.motion_state);
}

void read_motion(ByteReader& r, FlowRunState& run) {
  run.previous_bodies = read_bodies(r, "the previous step's ");
  run.motion_state = r.doubles();
  for (const double v : run.motion_state)
    if (!std::isfinite(v)) r.corrupt("its motion state is not finite");
}

void write_run_state(ByteWriter& w, CheckpointMeta meta, const FlowRunState& run, std::size_t blocks) {
  meta.step = run.state.steps_done;
  meta.time = run.state.time;
  write_meta(w, meta);
  w.value<std::int32_t>(run.state.have_previous ? 1 : 0);
  w.value<double>(run.state.dt_previous);
  w.value<double>(run.state.cfl);
  for (double v : run.first_l2) w.value<double>(v);
  write_frame_and_bodies(w, run);
  write_motion(w, run);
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
  if (opened.version >= 3) read_frame_and_bodies(r, cp.run);
  if (opened.version >= 4) read_motion(r, cp.run);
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
