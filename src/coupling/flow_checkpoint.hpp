#pragma once
// Checkpoints of a flow run: everything a restart needs to continue bit for bit (DESIGN.md "Files users
// touch"): the step count and time, whether a previous time level exists (BDF2), the reference residual
// and the whole residual history, and per block Q^n and Q^{n-1} as raw doubles. Grid positions are not
// stored: a rotating grid is a function of time and is recomputed from its initial vertices.

#include <array>
#include <filesystem>
#include <functional>
#include <vector>

#include "flow/flow_block.hpp"
#include "flow/time_stepper.hpp"
#include "parallel/block_distribution.hpp"

namespace freeflight::coupling {

struct ResidualRow {
  long step = 0;
  double time = 0.0;
  std::array<double, 5> l2{0, 0, 0, 0, 0};
};

// The run's own state: where it is and its residual history.
struct FlowRunState {
  flow::StepState state;
  std::array<double, 5> first_l2{0, 0, 0, 0, 0};
  std::vector<ResidualRow> history;
};

struct FlowCheckpoint {
  FlowRunState run;
  std::vector<std::vector<double>> q;       // per block, Q^n (whole ghosted storage)
  std::vector<std::vector<double>> q_prev;  // per block, Q^{n-1}
};

// Writes atomically (a temporary file renamed over `file`). Throws RunError on an I/O failure.
void write_flow_checkpoint(const std::filesystem::path& file, const FlowCheckpoint& cp);

// The same file from a run whose blocks are spread over the ranks. Collective: each block's two levels
// (levels(b) = Q^n then Q^{n-1}, equal sizes, concatenated) come from its owner to rank 0, which writes
// them in block order; one file for any rank count, so a restart may use another. Throws RunError on
// every rank when rank 0 cannot write.
void write_flow_checkpoint(const std::filesystem::path& file, const FlowRunState& run,
                           const parallel::BlockDistribution& d,
                           const std::function<std::vector<double>(std::size_t)>& levels);

// Every file the writers above may create for checkpoint `file` (itself and the temporary it is written
// through), for the results folder's list of what freeflight wrote (RunContext::record_output).
std::vector<std::filesystem::path> flow_checkpoint_files(const std::filesystem::path& file);

// Throws InputError when the file is missing, truncated or not a flow checkpoint. Blocks for which
// `wanted` is false are skipped and left empty (each rank reads only its own).
FlowCheckpoint read_flow_checkpoint(const std::filesystem::path& file,
                                    const std::function<bool(std::size_t)>& wanted = {});

}  // namespace freeflight::coupling
