#pragma once
// The overset assembly inside a flow run (issue 9; DESIGN.md "Overset assembly", "The time step in
// phases"): before every step whose poses differ from the last assembly's (once for fixed grids) the
// assembler (coupling/overset_setup.hpp) runs on every rank alike at the poses of every piece; this rank's
// blocks take its iblank, the flow's fill plan (flow/overset_fill.hpp) is rebuilt from its receivers, and
// the cells uncovered since the last assembly get every time level interpolated before the flow solve.
// Each assembly's counts go to overset.csv and its orphans (grid, cell, position) to orphans.csv.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/rigid_transform.hpp"
#include "coupling/flow_block_set.hpp"
#include "flow/overset_fill.hpp"
#include "io/csv_table.hpp"
#include "overset/assembly.hpp"

namespace freeflight::coupling {

// What went wrong: more orphans than the deck allows.
struct OrphanExcess {
  std::int64_t orphans = 0;
  long limit = 0;
  std::string first;  // "block 'bg' cell (3, 4, 1) at (0.1, 0.2, 0)"
};

class OversetRun {
 public:
  OversetRun(overset::Assembler assembler, long max_orphans);

  // Assembles at `poses` (one per piece of the run, in piece order) unless they equal the last
  // assembly's; returns whether it assembled. Every rank alike (collective only through the fresh
  // cells' messages). `fresh`: initialise the cells uncovered since the last assembly (false for the
  // first assembly of a process: its state comes from the free stream or a checkpoint).
  bool assemble(FlowBlockSet& set, std::span<const RigidTransform> poses, double gamma, bool fresh);

  flow::OversetFill* fill() { return &m_fill; }
  const overset::Assembly& last() const { return *m_last; }
  const overset::Assembler& assembler() const { return m_assembler; }
  // The last assembly's orphans exceed the limit.
  std::optional<OrphanExcess> excess(const FlowBlockSet& set) const;

  // rank 0: overset.csv (every assembly's counts) and orphans.csv, fresh or cut back to `restart_step`.
  void open_histories(const std::filesystem::path& dir, long restart_step, bool restart);
  // rank 0, after a good step: the row of the assembly in force, and its orphans (block and cell 1-based in
  // the deck's block) when it was assembled for this step.
  void record(const FlowBlockSet& set, long step, double time);
  void flush();

  // "overset assembly: N assemblies, boxes .. s, hole cut .. s, ...": the timed phases.
  std::string summary(double fill_seconds) const;

 private:
  overset::Assembler m_assembler;
  long m_max_orphans = 0;
  const overset::Assembly* m_last = nullptr;
  std::vector<RigidTransform> m_poses;  // of the last assembly
  flow::OversetFill m_fill;
  bool m_assembled_since_record = false;
  io::CsvTable m_counts, m_orphans;
};

// The pose in C of every piece of the run (piece order): its deck block's body's pose in C, or the
// identity for the background (fixed in C).
std::vector<RigidTransform> piece_poses(const FlowBlockSet& set, std::span<const int> block_body,
                                        std::span<const RigidTransform> body_poses);

// The run-wide receiver and fresh-cell lists of an assembly, in the flow layer's terms.
std::vector<flow::RunReceiver> run_receivers(const overset::Assembly& a);
std::vector<flow::RunFreshCell> run_fresh_cells(const overset::Assembly& a);

}  // namespace freeflight::coupling
