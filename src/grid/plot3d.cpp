#include "grid/plot3d.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>

#include "core/error.hpp"
#include "core/output_file.hpp"
#include "grid/metrics.hpp"

namespace freeflight::grid {

namespace {

using Bytes = std::vector<unsigned char>;

std::int64_t product(const std::array<int, 3>& d) { return std::int64_t(d[0]) * d[1] * d[2]; }

Bytes read_bytes(const std::filesystem::path& file) {
  // Only a regular file: a directory made the stream throw std::ios_base::failure, and a device or a
  // pipe may never end.
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(fmt::format("Plot3D file {}: cannot be opened: {}", file.string(), ec.message()));
  if (!ec && status.type() != std::filesystem::file_type::regular)
    throw InputError(fmt::format(
        "Plot3D file {}: is {}, expected a grid file", file.string(),
        status.type() == std::filesystem::file_type::directory ? "a directory" : "not a regular file"));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("Plot3D file {}: cannot be opened", file.string()));
  try {
    return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::ios_base::failure& e) {
    throw InputError(fmt::format("Plot3D file {}: cannot be read: {}", file.string(), e.what()));
  }
}

bool looks_like_text(const Bytes& b) {
  if (b.empty()) return false;
  const std::size_t n = std::min<std::size_t>(b.size(), 4096);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = b[i];
    if (!(c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f' || (c >= 0x20 && c < 0x7f)))
      return false;
  }
  return true;
}

// ---- binary --------------------------------------------------------------------------------------

// The bytes per vertex of a block record: 3 coordinates of 4 or 8 bytes, plus a 4-byte iblank.
struct Variant {
  Plot3dPrecision precision;
  bool iblank;
  int bytes_per_vertex() const {
    return 3 * (precision == Plot3dPrecision::single ? 4 : 8) + (iblank ? 4 : 0);
  }
};
constexpr Variant variants[] = {{Plot3dPrecision::single, false},
                                {Plot3dPrecision::single, true},
                                {Plot3dPrecision::double_precision, false},
                                {Plot3dPrecision::double_precision, true}};
std::optional<Variant> variant_for(std::int64_t bytes, std::int64_t vertices) {
  for (const Variant& v : variants)
    if (bytes == vertices * v.bytes_per_vertex()) return v;
  return std::nullopt;
}

class Cursor {
 public:
  Cursor(const Bytes& b, ByteOrder order, const std::string& file) : m_b(b), m_order(order), m_file(file) {}
  std::size_t pos() const { return m_pos; }
  std::size_t left() const { return m_b.size() - m_pos; }
  template <class T>
  T get(const char* what) {
    if (left() < sizeof(T))
      throw InputError(fmt::format("Plot3D file {}: truncated: the file ends at byte {} while reading {}",
                                   m_file, m_b.size(), what));
    const T v = load_value<T>(m_b.data() + m_pos, m_order);
    m_pos += sizeof(T);
    return v;
  }
  // A Fortran record's leading marker; returns the record length.
  std::int64_t open_record(const char* what) {
    m_record_begin = m_pos;
    const std::int32_t len = get<std::int32_t>(what);
    if (len < 0 || std::size_t(len) + 4 > left())
      throw InputError(
          fmt::format("Plot3D file {}: bad record marker at byte {} ({}): length {} but {} bytes follow",
                      m_file, m_record_begin, what, len, left()));
    m_record_end = m_pos + std::size_t(len);
    return len;
  }
  void close_record(const char* what) {
    if (m_pos != m_record_end)
      throw InputError(fmt::format("Plot3D file {}: bad record ({}) at byte {}: {} bytes long, {} expected",
                                   m_file, what, m_record_begin, m_record_end - m_record_begin - 4,
                                   m_pos - m_record_begin - 4));
    const std::size_t at = m_pos;
    const std::int32_t trail = get<std::int32_t>(what);
    const std::int32_t lead = load_value<std::int32_t>(m_b.data() + m_record_begin, m_order);
    if (trail != lead)
      throw InputError(
          fmt::format("Plot3D file {}: bad record marker at byte {} ({}): trailing length {} does not "
                      "match the leading {}",
                      m_file, at, what, trail, lead));
  }

 private:
  const Bytes& m_b;
  ByteOrder m_order;
  const std::string& m_file;
  std::size_t m_pos = 0;
  std::size_t m_record_begin = 0;
  std::size_t m_record_end = 0;
};

// The number of vertices of dims d, or -1 when a dimension is below 1 or the block would need more
// than `limit` vertices (more than the file has bytes or numbers): checked without overflow.
std::int64_t vertex_count(const std::array<int, 3>& d, std::int64_t limit) {
  std::int64_t n = 1;
  for (int v : d) {
    if (v < 1 || v > limit) return -1;
    n *= v;
    if (n > limit) return -1;
  }
  return n;
}

void check_dims(const std::array<int, 3>& d, int block, const std::string& file, std::int64_t file_bytes) {
  if (vertex_count(d, file_bytes) < 0)
    throw InputError(
        fmt::format("Plot3D file {}: bad dims of block {}: ({}, {}, {}){}", file, block + 1, d[0], d[1], d[2],
                    (d[0] < 1 || d[1] < 1 || d[2] < 1) ? "" : ", more vertices than the file holds"));
}

template <class Real>
void read_coords(Cursor& c, std::vector<double>& v, std::int64_t n) {
  v.resize(static_cast<std::size_t>(n));
  for (auto& x : v) x = static_cast<double>(c.get<Real>("coordinates"));
}

void read_block_data(Cursor& c, Plot3dGridBlock& blk, const Variant& var) {
  const std::int64_t n = product(blk.dims);
  for (auto* v : {&blk.x, &blk.y, &blk.z}) {
    if (var.precision == Plot3dPrecision::single)
      read_coords<float>(c, *v, n);
    else
      read_coords<double>(c, *v, n);
  }
  if (var.iblank) {
    blk.iblank.resize(static_cast<std::size_t>(n));
    for (auto& ib : blk.iblank) ib = c.get<std::int32_t>("iblank");
  }
}

// Fortran unformatted: [nblocks] [dims...] then one record per block.
std::optional<Plot3dGrid> parse_records(const Bytes& b, ByteOrder order, const std::string& file) {
  if (b.size() < 8) return std::nullopt;
  const std::int32_t first = load_value<std::int32_t>(b.data(), order);
  if (first != 4 && first != 12) return std::nullopt;
  if (b.size() < std::size_t(first) + 8 || load_value<std::int32_t>(b.data() + 4 + first, order) != first)
    return std::nullopt;  // not a record marker in this byte order
  // From here on the file is a Fortran record file in this byte order: errors are reported, not skipped.
  Plot3dGrid g;
  g.format = {Plot3dEncoding::binary, true, order, Plot3dPrecision::double_precision, first == 4, false};
  Cursor c(b, order, file);
  int nblocks = 1;
  if (first == 4) {
    c.open_record("block count");
    nblocks = c.get<std::int32_t>("block count");
    c.close_record("block count");
    if (nblocks < 1 || std::int64_t(nblocks) * 12 > std::int64_t(b.size()))
      throw InputError(fmt::format("Plot3D file {}: bad block count {}", file, nblocks));
  }
  g.blocks.resize(static_cast<std::size_t>(nblocks));
  const std::int64_t dims_len = c.open_record("dimensions");
  if (dims_len != 12 * std::int64_t(nblocks))
    throw InputError(
        fmt::format("Plot3D file {}: bad dims record: {} bytes for {} blocks of 3 dimensions (a 2-D "
                    "file is not supported)",
                    file, dims_len, nblocks));
  for (int n = 0; n < nblocks; ++n) {
    auto& d = g.blocks[n].dims;
    for (int& v : d) v = c.get<std::int32_t>("dimensions");
    check_dims(d, n, file, std::int64_t(b.size()));
  }
  c.close_record("dimensions");
  std::optional<Variant> var;
  for (int n = 0; n < nblocks; ++n) {
    const std::int64_t len = c.open_record("block coordinates");
    const auto v = variant_for(len, product(g.blocks[n].dims));
    if (!v)
      throw InputError(
          fmt::format("Plot3D file {}: bad record of block {}: {} bytes for {} vertices is none of "
                      "single/double precision with/without iblank",
                      file, n + 1, len, product(g.blocks[n].dims)));
    if (var && (var->precision != v->precision || var->iblank != v->iblank))
      throw InputError(
          fmt::format("Plot3D file {}: block {} differs from block 1 in precision or iblank", file, n + 1));
    var = v;
    read_block_data(c, g.blocks[n], *v);
    c.close_record("block coordinates");
  }
  if (c.left() != 0)
    throw InputError(fmt::format("Plot3D file {}: {} unexpected bytes after the last block", file, c.left()));
  g.format.precision = var->precision;
  g.format.iblank = var->iblank;
  return g;
}

// A raw stream: [nblocks] dims... data, or (single grid) dims data. Accepted only when the sizes add up.
std::optional<Plot3dGrid> parse_stream(const Bytes& b, ByteOrder order, bool multi, const std::string& file) {
  Cursor c(b, order, file);
  if (b.size() < (multi ? 16u : 12u)) return std::nullopt;
  int nblocks = 1;
  if (multi) {
    nblocks = c.get<std::int32_t>("block count");
    if (nblocks < 1 || std::int64_t(nblocks) * 12 + 4 > std::int64_t(b.size())) return std::nullopt;
  }
  Plot3dGrid g;
  g.format = {Plot3dEncoding::binary, false, order, Plot3dPrecision::double_precision, multi, false};
  g.blocks.resize(static_cast<std::size_t>(nblocks));
  std::int64_t vertices = 0;
  for (auto& blk : g.blocks) {
    for (int& v : blk.dims) v = c.get<std::int32_t>("dimensions");
    const std::int64_t n = vertex_count(blk.dims, std::int64_t(b.size()));
    if (n < 0) return std::nullopt;
    vertices += n;
    if (vertices > std::int64_t(b.size())) return std::nullopt;
  }
  const auto var = variant_for(std::int64_t(c.left()), vertices);
  if (!var) return std::nullopt;
  for (auto& blk : g.blocks) read_block_data(c, blk, *var);
  g.format.precision = var->precision;
  g.format.iblank = var->iblank;
  return g;
}

// ---- ASCII ---------------------------------------------------------------------------------------

// A Fortran list-directed repeat "n*value" lets a few bytes stand for many numbers; a grid file never
// needs more than 8 numbers per byte of it (a grid has at most one vertex per byte whatever its encoding:
// each step along i changes a coordinate, so it starts a new number or run of 2 characters at least;
// with iblank and the dims that is under 8 numbers per vertex). More is refused before it is expanded.
constexpr std::int64_t max_ascii_numbers_per_byte = 8;

std::vector<double> ascii_numbers(const Bytes& b, const std::string& file) {
  const std::int64_t max_numbers = max_ascii_numbers_per_byte * std::int64_t(b.size());
  std::vector<double> out;
  std::string tok;
  std::size_t i = 0;
  while (i < b.size()) {
    while (i < b.size() && (std::isspace(b[i]) || b[i] == ',')) ++i;
    if (i >= b.size()) break;
    tok.clear();
    while (i < b.size() && !std::isspace(b[i]) && b[i] != ',') tok.push_back(char(b[i++]));
    std::replace(tok.begin(), tok.end(), 'D', 'E');  // Fortran double-precision exponent
    std::replace(tok.begin(), tok.end(), 'd', 'e');
    std::int64_t repeat = 1;
    std::string value = tok;
    bool repeat_ok = true;
    if (const auto star = tok.find('*'); star != std::string::npos) {  // list-directed "n*value"
      const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + star, repeat);
      repeat_ok = ec == std::errc() && ptr == tok.data() + star && repeat >= 1;
      if (ec == std::errc::result_out_of_range) repeat_ok = true, repeat = max_numbers + 1;  // refused below
      value = tok.substr(star + 1);
    }
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || !repeat_ok)
      throw InputError(fmt::format("Plot3D file {}: '{}' is not a number (number {} of the file)", file, tok,
                                   out.size() + 1));
    if (repeat > max_numbers - std::int64_t(out.size()))
      throw InputError(fmt::format(
          "Plot3D file {}: the repeat count '{}' (number {} of the file) makes more numbers than a "
          "grid file of {} bytes can hold ({} per byte)",
          file, tok, out.size() + 1, b.size(), max_ascii_numbers_per_byte));
    out.insert(out.end(), static_cast<std::size_t>(repeat), v);
  }
  return out;
}

bool is_count(double v) { return v >= 1.0 && v <= 1e8 && v == std::floor(v); }

std::optional<Plot3dGrid> parse_ascii(const std::vector<double>& t, bool multi, const std::string& file) {
  std::size_t p = 0;
  int nblocks = 1;
  if (multi) {
    if (t.empty() || !is_count(t[0])) return std::nullopt;
    nblocks = int(t[p++]);
  }
  if (t.size() < p + 3 * std::size_t(nblocks)) return std::nullopt;
  Plot3dGrid g;
  g.format = {
      Plot3dEncoding::ascii, false, ByteOrder::little, Plot3dPrecision::double_precision, multi, false};
  g.blocks.resize(static_cast<std::size_t>(nblocks));
  std::int64_t vertices = 0;
  for (auto& blk : g.blocks)
    for (int& d : blk.dims) {
      if (!is_count(t[p])) return std::nullopt;
      d = int(t[p++]);
    }
  for (auto& blk : g.blocks) {
    const std::int64_t n = vertex_count(blk.dims, std::int64_t(t.size()));
    if (n < 0) return std::nullopt;
    vertices += n;
  }
  const std::int64_t rest = std::int64_t(t.size() - p);
  bool iblank;
  if (rest == 3 * vertices)
    iblank = false;
  else if (rest == 4 * vertices)
    iblank = true;
  else
    return std::nullopt;
  for (auto& blk : g.blocks) {
    const auto n = static_cast<std::size_t>(product(blk.dims));
    for (auto* v : {&blk.x, &blk.y, &blk.z}) {
      v->assign(t.begin() + std::ptrdiff_t(p), t.begin() + std::ptrdiff_t(p + n));
      p += n;
    }
    if (iblank) {
      blk.iblank.resize(n);
      for (std::size_t m = 0; m < n; ++m) {
        const double v = t[p++];
        // Negated comparisons, so that NaN is refused too; infinity fails the range.
        if (!(v == std::floor(v) && v >= std::numeric_limits<int>::min() &&
              v <= std::numeric_limits<int>::max()))
          throw InputError(fmt::format("Plot3D file {}: iblank value {} is not an integer", file, v));
        blk.iblank[m] = int(v);
      }
    }
  }
  g.format.iblank = iblank;
  return g;
}

}  // namespace

std::string describe(const Plot3dFormat& f) {
  return fmt::format(
      "{}{}{}{}, {}{}", f.encoding == Plot3dEncoding::ascii ? "ASCII" : "binary",
      f.encoding == Plot3dEncoding::binary ? (f.record_markers ? ", Fortran records" : ", no record markers")
                                           : "",
      f.encoding == Plot3dEncoding::binary
          ? (f.byte_order == ByteOrder::little ? ", little-endian" : ", big-endian")
          : "",
      f.encoding == Plot3dEncoding::binary
          ? (f.precision == Plot3dPrecision::single ? ", single precision" : ", double precision")
          : "",
      f.multi_grid ? "multi-grid" : "single-grid", f.iblank ? ", iblank" : "");
}

Plot3dGrid read_plot3d(const std::filesystem::path& path) {
  const std::string file = path.string();
  const Bytes b = read_bytes(path);
  if (b.empty()) throw InputError(fmt::format("Plot3D file {}: empty", file));
  if (looks_like_text(b)) {
    const auto t = ascii_numbers(b, file);
    if (auto g = parse_ascii(t, true, file)) return *g;
    if (auto g = parse_ascii(t, false, file)) return *g;
    throw InputError(
        fmt::format("Plot3D file {}: ASCII file of {} numbers matches no 3-D whole grid layout "
                    "(multi- or single-grid, with or without iblank): truncated or bad dims",
                    file, t.size()));
  }
  // Fortran records first. A raw stream may begin with bytes that look like a record marker (a block
  // count of 4 followed by a 4), so a failure there is kept and reported only if no stream layout fits.
  std::optional<InputError> record_error;
  for (ByteOrder order : {ByteOrder::little, ByteOrder::big}) {
    try {
      if (auto g = parse_records(b, order, file)) return *g;
    } catch (const InputError& e) {
      if (!record_error) record_error = e;
    }
  }
  for (bool multi : {true, false})
    for (ByteOrder order : {ByteOrder::little, ByteOrder::big})
      if (auto g = parse_stream(b, order, multi, file)) return *g;
  if (record_error) throw *record_error;
  throw InputError(
      fmt::format("Plot3D file {}: {} bytes that match no 3-D whole Plot3D grid layout (Fortran "
                  "records or raw stream, either byte order, multi- or single-grid, single or double "
                  "precision, with or without iblank): truncated, bad dims or bad record marker",
                  file, b.size()));
}

void write_plot3d(const std::filesystem::path& path, std::span<const Plot3dGridBlock> blocks,
                  const Plot3dFormat& f) {
  const std::string file = path.string();
  if (blocks.empty()) throw RunError(fmt::format("Plot3D file {}: no blocks to write", file));
  if (!f.multi_grid && blocks.size() != 1)
    throw RunError(
        fmt::format("Plot3D file {}: a single-grid file holds one block, not {}", file, blocks.size()));
  for (const auto& blk : blocks) {
    const auto n = static_cast<std::size_t>(product(blk.dims));
    if (blk.x.size() != n || blk.y.size() != n || blk.z.size() != n || (f.iblank && blk.iblank.size() != n))
      throw RunError(fmt::format("Plot3D file {}: block arrays do not match its dims", file));
  }
  std::string out;
  if (f.encoding == Plot3dEncoding::ascii) {
    if (f.multi_grid) out += fmt::format("{}\n", blocks.size());
    for (const auto& blk : blocks) out += fmt::format("{} {} {}\n", blk.dims[0], blk.dims[1], blk.dims[2]);
    for (const auto& blk : blocks) {
      for (const auto* v : {&blk.x, &blk.y, &blk.z}) {
        for (std::size_t m = 0; m < v->size(); ++m)
          out += fmt::format("{:.17g}{}", (*v)[m], (m % 4 == 3 || m + 1 == v->size()) ? '\n' : ' ');
      }
      if (f.iblank)
        for (std::size_t m = 0; m < blk.iblank.size(); ++m)
          out += fmt::format("{}{}", blk.iblank[m], (m % 10 == 9 || m + 1 == blk.iblank.size()) ? '\n' : ' ');
    }
  } else {
    BinaryWriter w(f.byte_order, f.record_markers);
    if (f.multi_grid) {
      w.begin_record();
      w.put(static_cast<std::int32_t>(blocks.size()));
      w.end_record();
    }
    w.begin_record();
    for (const auto& blk : blocks)
      for (int d : blk.dims) w.put(static_cast<std::int32_t>(d));
    w.end_record();
    for (const auto& blk : blocks) {
      w.begin_record();
      for (const auto* v : {&blk.x, &blk.y, &blk.z})
        for (double x : *v) {
          if (f.precision == Plot3dPrecision::single)
            w.put(static_cast<float>(x));
          else
            w.put(x);
        }
      if (f.iblank)
        for (int ib : blk.iblank) w.put(static_cast<std::int32_t>(ib));
      w.end_record();
    }
    out = w.buffer();
  }
  write_whole_file(path, {out});  // every write and the close checked (full disk)
}

std::vector<StructuredBlock> to_structured_blocks(const Plot3dGrid& grid, const std::filesystem::path& path,
                                                  int first_index) {
  const std::string file = path.string();
  std::vector<StructuredBlock> out;
  out.reserve(grid.blocks.size());
  for (std::size_t n = 0; n < grid.blocks.size(); ++n) {
    const auto& blk = grid.blocks[n];
    const auto d = blk.dims;
    if (d[0] < 2 || d[1] < 2 || d[2] < 2)
      throw InputError(
          fmt::format("Plot3D file {}: block {} has ({}, {}, {}) vertices: freeflight needs at least 2 "
                      "per direction (one cell; make a 2-D case one cell thick)",
                      file, n + 1, d[0], d[1], d[2]));
    StructuredBlock b(fmt::format("{}-{}", path.stem().string(), n + 1), first_index + int(n),
                      {d[0] - 1, d[1] - 1, d[2] - 1}, file);
    auto at = [&](int i, int j, int k) {
      return std::size_t(i) + std::size_t(d[0]) * (std::size_t(j) + std::size_t(d[1]) * k);
    };
    for_each_index(b.vertex_box(), [&](int i, int j, int k) {
      const std::size_t m = at(i, j, k);
      b.set_vertex(i, j, k, Vec3{blk.x[m], blk.y[m], blk.z[m]});
    });
    extrapolate_ghost_vertices(b);
    if (!blk.iblank.empty()) {
      auto ib = b.iblank().view();
      for_each_index(b.cell_box(), [&](int i, int j, int k) {
        bool hole = false, fringe = false;
        for (int c = 0; c < 8; ++c) {
          const int v = blk.iblank[at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
          hole = hole || v == 0;
          fringe = fringe || v < 0;
        }
        ib(i, j, k) = hole ? iblank_hole : (fringe ? iblank_fringe : iblank_active);
      });
    }
    out.push_back(std::move(b));
  }
  return out;
}

Plot3dGridBlock from_structured_block(const StructuredBlock& b, bool with_iblank) {
  Plot3dGridBlock blk;
  blk.dims = b.vertex_counts();
  const auto n = static_cast<std::size_t>(product(blk.dims));
  blk.x.resize(n);
  blk.y.resize(n);
  blk.z.resize(n);
  std::size_t m = 0;
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    const Vec3 v = b.vertex(i, j, k);
    blk.x[m] = v.x;
    blk.y[m] = v.y;
    blk.z[m] = v.z;
    ++m;
  });
  if (with_iblank) {
    blk.iblank.resize(n);
    const auto cells = b.cells();
    const auto ib = b.iblank().view();
    m = 0;
    for_each_index(b.vertex_box(), [&](int i, int j, int k) {
      bool active = false, fringe = false;
      for (int c = 0; c < 8; ++c) {
        const int ci = i - 1 + (c & 1), cj = j - 1 + ((c >> 1) & 1), ck = k - 1 + ((c >> 2) & 1);
        if (ci < 0 || cj < 0 || ck < 0 || ci >= cells[0] || cj >= cells[1] || ck >= cells[2]) continue;
        active = active || ib(ci, cj, ck) == iblank_active;
        fringe = fringe || ib(ci, cj, ck) == iblank_fringe;
      }
      blk.iblank[m++] = active ? 1 : (fringe ? -1 : 0);
    });
  }
  return blk;
}

std::vector<StructuredBlock> read_plot3d_grid(const std::filesystem::path& file, int first_index) {
  auto blocks = to_structured_blocks(read_plot3d(file), file, first_index);
  for (const auto& b : blocks) validate_geometry(b);
  return blocks;
}

void write_plot3d_grid(const std::filesystem::path& file, std::span<const StructuredBlock> blocks,
                       const Plot3dFormat& format) {
  std::vector<Plot3dGridBlock> raw;
  raw.reserve(blocks.size());
  for (const auto& b : blocks) raw.push_back(from_structured_block(b, format.iblank));
  write_plot3d(file, raw, format);
}

}  // namespace freeflight::grid
