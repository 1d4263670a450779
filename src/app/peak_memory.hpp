#pragma once
// The memory a run took: this process's peak resident set and, for a flow run, the bytes per interior
// cell (issue 12 counts memory as peak RSS over cells). The run log ends with it (run_command.cpp);
// bench/memory reads it back.

#include <cstdint>
#include <string>
#include <vector>

namespace freeflight::app {

// This process's peak resident set in bytes: VmHWM of /proc/self/status (the high-water mark of this
// program image), else getrusage's ru_maxrss; 0 where neither is available.
std::int64_t peak_resident_bytes();

// What each rank took: its peak resident bytes and the interior cells it owned (0 for a run without flow).
struct RankMemory {
  std::int64_t peak_bytes = 0;
  std::int64_t cells = 0;
};

// Every rank's RankMemory, gathered on every rank (collective: every rank calls it, in rank order).
std::vector<RankMemory> gather_rank_memory(const RankMemory& mine);

// The report line: "memory: peak resident 312.4 MiB, 1,632 B per interior cell (200,704 cells)" on one
// rank; with several ranks each rank's figure and the sum over them.
std::string memory_report(const std::vector<RankMemory>& ranks);

}  // namespace freeflight::app
