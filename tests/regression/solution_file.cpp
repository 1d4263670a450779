#include "solution_file.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "core/binary_io.hpp"
#include "core/error.hpp"

namespace freeflight::regression {

namespace {

// Fortran unformatted records in a whole file held in memory.
class RecordReader {
 public:
  explicit RecordReader(const std::filesystem::path& file) : m_file(file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(fmt::format("solution file {}: cannot be opened", file.string()));
    m_data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    // The first record is the block count: 4 bytes, so its marker tells the byte order.
    if (m_data.size() < 4) fail("too short for a Plot3D file");
    m_order =
        load_value<std::uint32_t>(bytes(0), ByteOrder::little) == 4 ? ByteOrder::little : ByteOrder::big;
  }

  // The next record's payload, as bytes.
  std::string_view record(const char* what) {
    if (m_pos + 4 > m_data.size()) fail(fmt::format("ends before the {} record", what));
    const std::uint32_t n = load_value<std::uint32_t>(bytes(m_pos), m_order);
    if (m_pos + 8 + std::size_t(n) > m_data.size()) fail(fmt::format("truncated in the {} record", what));
    const std::uint32_t tail = load_value<std::uint32_t>(bytes(m_pos + 4 + n), m_order);
    if (tail != n) fail(fmt::format("bad record marker in the {} record ({} vs {})", what, n, tail));
    const std::string_view payload(m_data.data() + m_pos + 4, n);
    m_pos += 8 + std::size_t(n);
    return payload;
  }
  template <class T>
  std::vector<T> values(std::string_view payload) const {
    std::vector<T> v(payload.size() / sizeof(T));
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = load_value<T>(reinterpret_cast<const unsigned char*>(payload.data()) + i * sizeof(T), m_order);
    return v;
  }
  bool at_end() const { return m_pos == m_data.size(); }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(fmt::format("solution file {}: {}", m_file.string(), why));
  }

 private:
  const unsigned char* bytes(std::size_t at) const {
    return reinterpret_cast<const unsigned char*>(m_data.data()) + at;
  }
  std::filesystem::path m_file;
  std::string m_data;
  std::size_t m_pos = 0;
  ByteOrder m_order = ByteOrder::little;
};

}  // namespace

SolutionFile read_solution_file(const std::filesystem::path& file) {
  RecordReader r(file);
  const std::string_view count = r.record("block count");
  if (count.size() != 4) r.fail("the first record is not a block count (multi-grid files only)");
  const int nb = r.values<std::int32_t>(count).at(0);
  if (nb < 1) r.fail(fmt::format("block count {}", nb));
  const std::vector<std::int32_t> dims = r.values<std::int32_t>(r.record("dimensions"));
  SolutionFile f;
  // q files give 3 dimensions per block, function files 4 (the last is the variable count).
  if (dims.size() == 3 * std::size_t(nb))
    f.q_file = true;
  else if (dims.size() != 4 * std::size_t(nb))
    r.fail(fmt::format("{} dimensions for {} blocks: neither a q nor a function file", dims.size(), nb));
  const std::size_t per = f.q_file ? 3 : 4;
  for (int b = 0; b < nb; ++b) {
    SolutionBlock blk;
    for (std::size_t d = 0; d < 3; ++d) blk.dims[d] = dims[per * std::size_t(b) + d];
    blk.variables = f.q_file ? 5 : dims[per * std::size_t(b) + 3];
    if (blk.dims[0] < 1 || blk.dims[1] < 1 || blk.dims[2] < 1 || blk.variables < 1)
      r.fail(fmt::format("bad dimensions of block {}", b + 1));
    if (f.q_file) {
      const std::vector<double> h = r.values<double>(r.record("q header"));
      if (h.size() != 4) r.fail(fmt::format("q header of block {} holds {} values, not 4", b + 1, h.size()));
      for (std::size_t c = 0; c < 4; ++c) blk.header[c] = h[c];
    }
    const std::string_view data = r.record("block values");
    if (data.size() != blk.points() * std::size_t(blk.variables) * sizeof(double))
      r.fail(fmt::format("block {}: {} bytes of values for {} points x {} variables in double precision",
                         b + 1, data.size(), blk.points(), blk.variables));
    blk.values = r.values<double>(data);
    f.blocks.push_back(std::move(blk));
  }
  if (!r.at_end()) r.fail("bytes after the last block");
  return f;
}

}  // namespace freeflight::regression
