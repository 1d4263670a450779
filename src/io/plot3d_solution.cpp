#include "io/plot3d_solution.hpp"

#include <fmt/core.h>

#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/output_file.hpp"

namespace freeflight::io {

namespace {

// Collects values and writes them as ASCII or binary with the requested layout.
class Sink {
 public:
  explicit Sink(const Plot3dSolutionFormat& f) : m_f(f), m_bin(f.byte_order, f.record_markers && !f.ascii) {}
  void begin_record() {
    if (!m_f.ascii) m_bin.begin_record();
  }
  void end_record() {
    if (m_f.ascii) {
      if (!m_text.empty() && m_text.back() != '\n') m_text += '\n';
      m_count = 0;
    } else {
      m_bin.end_record();
    }
  }
  void integer(int v) {
    if (m_f.ascii)
      separate(fmt::format("{}", v), 10);
    else
      m_bin.put(static_cast<std::int32_t>(v));
  }
  void real(double v) {
    if (m_f.ascii)
      separate(fmt::format("{:.17g}", v), 4);
    else if (m_f.single_precision)
      m_bin.put(static_cast<float>(v));
    else
      m_bin.put(v);
  }
  void save(const std::filesystem::path& file) const {
    const std::string& out = m_f.ascii ? m_text : m_bin.buffer();
    write_whole_file(file, {out});  // every write and the close checked (full disk)
  }

 private:
  void separate(const std::string& s, int per_line) {
    if (m_count > 0) m_text += (m_count % per_line == 0) ? '\n' : ' ';
    m_text += s;
    ++m_count;
  }
  Plot3dSolutionFormat m_f;
  BinaryWriter m_bin;
  std::string m_text;
  long m_count = 0;
};

void check(const Plot3dSolutionFormat& f, std::size_t nblocks, const std::filesystem::path& file) {
  if (nblocks == 0) throw RunError(fmt::format("Plot3D output {}: no blocks", file.string()));
  if (!f.multi_grid && nblocks != 1)
    throw RunError(
        fmt::format("Plot3D output {}: a single-grid file holds one block, not {}", file.string(), nblocks));
}

}  // namespace

std::array<std::vector<double>, 5> vertex_average(const Plot3dQBlock& b) {
  const auto c = b.cells;
  if (b.q.data == nullptr || b.q.layout.n != c || b.q.layout.ghosts < 1 || b.q.layout.ncomp < 5)
    throw RunError("Plot3D q output: q must be a cell array with at least 1 ghost layer and 5 components");
  const bool have_iblank = b.iblank.data != nullptr;
  if (have_iblank && (b.iblank.layout.n != c || b.iblank.layout.ghosts < 1))
    throw RunError("Plot3D q output: iblank must be a cell array with at least 1 ghost layer");
  std::array<std::vector<double>, 5> out;
  const IndexBox verts{{0, 0, 0}, {c[0] + 1, c[1] + 1, c[2] + 1}};
  for (auto& v : out) v.reserve(static_cast<std::size_t>(verts.count()));
  for_each_index(verts, [&](int i, int j, int k) {
    double sum[5] = {0, 0, 0, 0, 0}, sum_all[5] = {0, 0, 0, 0, 0};
    int used = 0;
    for (int n = 0; n < 8; ++n) {
      const int ci = i - 1 + (n & 1), cj = j - 1 + ((n >> 1) & 1), ck = k - 1 + ((n >> 2) & 1);
      const bool hole = have_iblank && b.iblank(ci, cj, ck) == 0;
      for (int m = 0; m < 5; ++m) {
        const double v = b.q(ci, cj, ck, m);
        sum_all[m] += v;
        if (!hole) sum[m] += v;
      }
      used += hole ? 0 : 1;
    }
    for (int m = 0; m < 5; ++m) out[m].push_back(used > 0 ? sum[m] / used : sum_all[m] / 8.0);
  });
  return out;
}

void write_plot3d_q(const std::filesystem::path& file, std::span<const Plot3dQBlock> blocks,
                    const Plot3dSolutionFormat& f) {
  check(f, blocks.size(), file);
  Sink s(f);
  if (f.multi_grid) {
    s.begin_record();
    s.integer(int(blocks.size()));
    s.end_record();
  }
  s.begin_record();
  for (const auto& b : blocks)
    for (int d = 0; d < 3; ++d) s.integer(b.cells[d] + 1);
  s.end_record();
  for (const auto& b : blocks) {
    const auto q = vertex_average(b);
    s.begin_record();
    for (double h : {b.header.mach, b.header.alpha, b.header.reynolds, b.header.time}) s.real(h);
    s.end_record();
    s.begin_record();
    for (const auto& var : q)
      for (double v : var) s.real(v);
    s.end_record();
  }
  s.save(file);
}

void write_plot3d_function(const std::filesystem::path& file, std::span<const Plot3dFunctionBlock> blocks,
                           const Plot3dSolutionFormat& f) {
  check(f, blocks.size(), file);
  for (const auto& b : blocks)
    if (b.values.data == nullptr || b.values.layout.n != b.cells)
      throw RunError(
          fmt::format("Plot3D function output {}: values do not match the block's cells", file.string()));
  Sink s(f);
  if (f.multi_grid) {
    s.begin_record();
    s.integer(int(blocks.size()));
    s.end_record();
  }
  s.begin_record();
  for (const auto& b : blocks) {
    for (int d = 0; d < 3; ++d) s.integer(b.cells[d]);
    s.integer(b.values.layout.ncomp);
  }
  s.end_record();
  for (const auto& b : blocks) {
    s.begin_record();
    for (int m = 0; m < b.values.layout.ncomp; ++m)
      for_each_index(IndexBox{{0, 0, 0}, b.cells},
                     [&](int i, int j, int k) { s.real(b.values(i, j, k, m)); });
    s.end_record();
  }
  s.save(file);
}

}  // namespace freeflight::io
