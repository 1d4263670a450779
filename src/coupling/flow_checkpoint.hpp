#pragma once
// Checkpoints of a flow run: everything a restart needs to continue bit for bit (DESIGN.md "Files users
// touch"): the step count and time, whether a previous time level exists (BDF2) and the previous time
// step (variable-step BDF2), the automatic CFL control's CFL, the reference residual, frame C's offset
// X_C and velocity V_C and each body's pose in C with its screw velocity (DESIGN.md "The pinned mode,
// precisely": a restart takes them from here instead of recomputing a closed form), the whole residual
// history, and per block Q^n and Q^{n-1} as raw doubles. Grid positions are not stored: a block's
// vertices are its pose applied to its reference vertices.
//
// The file is a checkpoint envelope (coupling/checkpoint_file.hpp: checksum, deck entries, atomic
// replacement keeping `<file>.prev`) around this payload, version 3:
//   meta | have_previous i32 | dt_previous f64 (variable-step BDF2) | cfl f64 (automatic CFL control)
//   | first_l2 5 x f64
//   | frame_offset 3 x f64 | frame_velocity 3 x f64 | bodies: n, then per body R 9 x f64 (row-major),
//     t 3 x f64, velocity 3 x f64, omega 3 x f64                               (version 3 on)
//   | previous bodies: as bodies, the poses of the step before | motion state: a count and its doubles
//                                                                              (version 4 on)
//   | history: n, then n x (step i64, time f64, l2 5 x f64)
//   | blocks: n, then per block Q^n and Q^{n-1} (each a count and its doubles)
// Version 2 files (no frame or bodies) still read: frame C at rest at the origin, no bodies; version 3
// files have no previous poses and no motion state.
// To add a field: bump flow_checkpoint_version, write the field where it belongs, and read it only
// `if (version >= N)` (older files get the default).

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "core/vec3.hpp"
#include "coupling/checkpoint_file.hpp"
#include "flow/flow_block.hpp"
#include "flow/time_stepper.hpp"
#include "motion/pose_source.hpp"
#include "parallel/block_distribution.hpp"

namespace freeflight::coupling {

inline constexpr std::uint32_t flow_checkpoint_version = 4;

struct ResidualRow {
  long step = 0;
  double time = 0.0;
  std::array<double, 5> l2{0, 0, 0, 0, 0};
};

// The run's own state: where it is, where frame C and the bodies are, and its residual history.
struct FlowRunState {
  flow::StepState state;
  std::array<double, 5> first_l2{0, 0, 0, 0, 0};
  Vec3 frame_offset{};    // X_C: the origin of frame C in the inertial frame, non-dimensional
  Vec3 frame_velocity{};  // V_C: the velocity of frame C in the inertial frame, non-dimensional
  // Per body (FlowConfig::bodies order): its pose in C (body -> C) and the inertial velocity of its
  // origin and angular velocity, C axes, non-dimensional (as flow::GridPose takes them).
  std::vector<motion::BodyKinematics> bodies;
  // The same at the step before (empty before the first step): a restart of an overset free flight
  // re-assembles at them, as the fresh cells' Q^{n-1} stencils were found there.
  std::vector<motion::BodyKinematics> previous_bodies;
  // The state of the motion that drives the bodies (FlowMotionHooks::save), empty with pose sources.
  std::vector<double> motion_state;
  std::vector<ResidualRow> history;
};

struct FlowCheckpoint {
  CheckpointMeta meta;  // its step and time are those of run.state
  FlowRunState run;
  std::vector<std::vector<double>> q;       // per block, Q^n (whole ghosted storage)
  std::vector<std::vector<double>> q_prev;  // per block, Q^{n-1}
};

// Writes atomically. Throws WriteError on an I/O failure (the previous checkpoint intact).
void write_flow_checkpoint(const std::filesystem::path& file, const FlowCheckpoint& cp);

// The same file from a run whose blocks are spread over the ranks. Collective: each block's two levels
// (levels(b) = Q^n then Q^{n-1}, equal sizes, concatenated) come from its owner to rank 0, which writes
// them in block order; one file for any rank count, so a restart may use another. Throws WriteError on
// every rank when rank 0 cannot write. meta.step and meta.time are taken from `run`.
void write_flow_checkpoint(const std::filesystem::path& file, CheckpointMeta meta, const FlowRunState& run,
                           const parallel::BlockDistribution& d,
                           const std::function<std::vector<double>(std::size_t)>& levels);

// Every file the writers above may create for checkpoint `file` (itself, the temporary it is written
// through and the previous one kept), for the results folder's list of what freeflight wrote
// (RunContext::record_output).
std::vector<std::filesystem::path> flow_checkpoint_files(const std::filesystem::path& file);

// Throws InputError when the file (and its .prev) is missing, damaged, of another kind or out of range
// (a body pose that is not finite or whose R is not a rotation within 1e-6 is out of range).
// Blocks for which `wanted` is false are skipped and left empty (each rank reads only its own).
FlowCheckpoint read_flow_checkpoint(const std::filesystem::path& file,
                                    const std::function<bool(std::size_t)>& wanted = {});

}  // namespace freeflight::coupling
