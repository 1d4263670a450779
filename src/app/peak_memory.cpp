#include "app/peak_memory.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <fstream>
#include <sstream>

#include "parallel/mpi_env.hpp"

namespace freeflight::app {

namespace {

constexpr double mib = 1024.0 * 1024.0;

// 1234567 -> "1,234,567".
std::string grouped(std::int64_t n) {
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return n < 0 ? "-" + out : out;
}

std::string per_cell(std::int64_t bytes, std::int64_t cells) {
  return fmt::format("{} B per interior cell", grouped((bytes + cells / 2) / cells));
}

}  // namespace

std::int64_t peak_resident_bytes() {
  // VmHWM rather than ru_maxrss: the program executes itself once at start-up (flow/thread_count.hpp),
  // and ru_maxrss keeps the larger of the two images, VmHWM this one's.
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    std::istringstream in(line.substr(6));
    std::int64_t kib = 0;
    if (in >> kib) return kib * 1024;
  }
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) == 0) return std::int64_t(u.ru_maxrss) * 1024;  // KiB on Linux
  return 0;
}

std::vector<RankMemory> gather_rank_memory(const RankMemory& mine) {
  const int p = parallel::size(), r = parallel::rank();
  // Byte counts below 2^53 are exact in a double; each entry is set by one rank only.
  std::vector<double> v(2 * std::size_t(p), 0.0);
  v[2 * std::size_t(r)] = double(mine.peak_bytes);
  v[2 * std::size_t(r) + 1] = double(mine.cells);
  parallel::merge_disjoint(v);
  std::vector<RankMemory> all(static_cast<std::size_t>(p));
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = {std::int64_t(v[2 * i]), std::int64_t(v[2 * i + 1])};
  return all;
}

std::string memory_report(const std::vector<RankMemory>& ranks) {
  std::int64_t bytes = 0, cells = 0;
  for (const RankMemory& m : ranks) {
    bytes += m.peak_bytes;
    cells += m.cells;
  }
  if (ranks.size() == 1) {
    std::string s = fmt::format("memory: peak resident {:.1f} MiB", double(bytes) / mib);
    if (cells > 0) s += fmt::format(", {} ({} cells)", per_cell(bytes, cells), grouped(cells));
    return s;
  }
  std::string s = "memory: peak resident";
  for (std::size_t r = 0; r < ranks.size(); ++r) {
    s += fmt::format("{} {:.1f} MiB on rank {}", r ? "," : "", double(ranks[r].peak_bytes) / mib, r);
    if (ranks[r].cells > 0)
      s += fmt::format(" ({} of its {})", per_cell(ranks[r].peak_bytes, ranks[r].cells),
                       grouped(ranks[r].cells));
  }
  s += fmt::format("; {} ranks together {:.1f} MiB", ranks.size(), double(bytes) / mib);
  if (cells > 0) s += fmt::format(", {} ({} cells)", per_cell(bytes, cells), grouped(cells));
  return s;
}

}  // namespace freeflight::app
