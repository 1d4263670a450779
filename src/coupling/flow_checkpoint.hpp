#pragma once
// Checkpoints of a flow run: everything a restart needs to continue bit for bit (DESIGN.md "Files users
// touch"): the step count and time, whether a previous time level exists (BDF2), the reference residual
// and the whole residual history, and per block Q^n and Q^{n-1} as raw doubles. Grid positions are not
// stored: a rotating grid is a function of time and is recomputed from its initial vertices.

#include <array>
#include <filesystem>
#include <vector>

#include "flow/flow_block.hpp"
#include "flow/time_stepper.hpp"

namespace freeflight::coupling {

struct ResidualRow {
  long step = 0;
  double time = 0.0;
  std::array<double, 5> l2{0, 0, 0, 0, 0};
};

struct FlowCheckpoint {
  flow::StepState state;
  std::array<double, 5> first_l2{0, 0, 0, 0, 0};
  std::vector<ResidualRow> history;
  std::vector<std::vector<double>> q;       // per block, Q^n (whole ghosted storage)
  std::vector<std::vector<double>> q_prev;  // per block, Q^{n-1}
};

// Writes atomically (a temporary file renamed over `file`). Throws RunError on an I/O failure.
void write_flow_checkpoint(const std::filesystem::path& file, const FlowCheckpoint& cp);
// Throws InputError when the file is missing, truncated or not a flow checkpoint.
FlowCheckpoint read_flow_checkpoint(const std::filesystem::path& file);

}  // namespace freeflight::coupling
