#include "case/pose_table_csv.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/euler.hpp"

namespace freeflight::deck {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The file's lines as cells, skipping comments and blank lines, with the line number of the last one.
class PoseCsv {
 public:
  explicit PoseCsv(const std::filesystem::path& file) : m_file(file), m_in(file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec) || !m_in)
      throw InputError(
          fmt::format("{}: cannot read the pose table (no such file, relative to the deck)", file.string()));
  }

  bool next(std::vector<std::string>& cells) {
    std::string text;
    while (std::getline(m_in, text)) {
      ++m_line;
      const std::string_view t = trim(text);
      if (t.empty() || t.front() == '#') continue;
      cells.clear();
      std::size_t start = 0;
      while (true) {
        const std::size_t comma = t.find(',', start);
        cells.emplace_back(trim(t.substr(start, comma == std::string_view::npos ? t.npos : comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
      }
      return true;
    }
    return false;
  }

  int line() const { return m_line; }
  [[noreturn]] void fail(const std::string& what) const { fail_at(m_line, what); }
  [[noreturn]] void fail_at(int line, const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", m_file.string(), line, what));
  }
  [[noreturn]] void fail_file(const std::string& what) const {
    throw InputError(fmt::format("{}: {}", m_file.string(), what));
  }

  double number(const std::string& cell, std::string_view column) const {
    double v = 0.0;
    const char* end = cell.data() + cell.size();
    const auto [ptr, ec] = std::from_chars(cell.data(), end, v);
    if (cell.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
      fail(fmt::format("column '{}': found '{}', expected a finite number", column, cell));
    return v;
  }

 private:
  std::filesystem::path m_file;
  std::ifstream m_in;
  int m_line = 0;
};

constexpr std::array<std::string_view, 8> quaternion_columns{"time", "x", "y", "z", "qw", "qx", "qy", "qz"};
constexpr std::array<std::string_view, 7> euler_columns{"time", "x", "y", "z", "yaw", "pitch", "roll"};

// Where each wanted column is in the header (every one once, no other).
template <std::size_t N>
std::array<std::size_t, N> column_positions(const PoseCsv& r, const std::vector<std::string>& header,
                                            const std::array<std::string_view, N>& wanted,
                                            std::string_view layout) {
  std::array<std::size_t, N> at{};
  std::array<bool, N> seen{};
  for (std::size_t c = 0; c < header.size(); ++c) {
    std::size_t k = 0;
    while (k < N && wanted[k] != header[c]) ++k;
    if (k == N) r.fail(fmt::format("unknown column '{}', expected the columns {}", header[c], layout));
    if (seen[k]) r.fail(fmt::format("column '{}' appears twice", header[c]));
    seen[k] = true;
    at[k] = c;
  }
  for (std::size_t k = 0; k < N; ++k)
    if (!seen[k]) r.fail(fmt::format("missing column '{}', expected the columns {}", wanted[k], layout));
  return at;
}

}  // namespace

motion::PoseTable read_pose_table(const std::filesystem::path& csv, const PoseTableFormat& format) {
  PoseCsv r(csv);
  const bool quaternion = format.attitude == PoseAttitudeForm::quaternion;
  const std::string layout = quaternion ? "time, x, y, z, qw, qx, qy, qz (attitude = \"quaternion\")"
                                        : "time, x, y, z, yaw, pitch, roll (attitude = \"euler321\")";
  std::vector<std::string> cells;
  if (!r.next(cells)) r.fail_file(fmt::format("the file is empty, expected a header line: {}", layout));
  const int header_line = r.line();
  const std::size_t columns = cells.size();
  std::vector<std::size_t> at;  // position of time, x, y, z, then the attitude's columns
  if (quaternion) {
    const auto a = column_positions(r, cells, quaternion_columns, layout);
    at.assign(a.begin(), a.end());
  } else {
    const auto a = column_positions(r, cells, euler_columns, layout);
    at.assign(a.begin(), a.end());
  }
  const auto& names =
      quaternion ? std::vector<std::string_view>(quaternion_columns.begin(), quaternion_columns.end())
                 : std::vector<std::string_view>(euler_columns.begin(), euler_columns.end());

  motion::PoseTable table;
  int previous_line = 0;
  double previous_time = 0.0;  // as written
  while (r.next(cells)) {
    if (cells.size() != columns)
      r.fail(fmt::format("found {} values, expected {} (one per column of the header on line {})",
                         cells.size(), columns, header_line));
    std::vector<double> v(at.size());
    for (std::size_t k = 0; k < at.size(); ++k) v[k] = r.number(cells[at[k]], names[k]);
    if (!table.time.empty() && !(v[0] > previous_time))
      r.fail(fmt::format("time {} after {} on line {}: expected strictly increasing times", cells[at[0]],
                         previous_time, previous_line));
    const double t = v[0] * format.time_scale;
    if (!table.time.empty() && !(t > table.time.back()))
      r.fail(
          fmt::format("time {} after {} on line {}: the same time in the run's units ({:.17g}), expected "
                      "times that differ after conversion",
                      cells[at[0]], previous_time, previous_line, t));
    Quat q;
    if (quaternion) {
      q = Quat{v[4], v[5], v[6], v[7]};
      const double n = norm(q);
      if (!(std::abs(n - 1.0) <= 1e-3))
        r.fail(
            fmt::format("qw, qx, qy, qz of norm {:.6g}, expected a unit quaternion (norm 1 within 1e-3, "
                        "scalar first)",
                        n));
      q = normalized(q);
    } else {
      q = to_quat(Euler321{v[4] * format.angle_scale, v[5] * format.angle_scale, v[6] * format.angle_scale});
    }
    table.time.push_back(t);
    table.position.push_back(Vec3{v[1], v[2], v[3]} * format.length_scale);
    table.attitude.push_back(q);
    previous_time = v[0];
    previous_line = r.line();
  }
  if (table.time.size() < 2)
    r.fail_file(fmt::format("{} data row{} after the header, expected at least 2 (a pose history)",
                            table.time.size(), table.time.size() == 1 ? "" : "s"));
  // Guards the invariants the reader has checked row by row.
  if (const std::string why = motion::check_pose_table(table); !why.empty()) r.fail_file(why);
  return table;
}

}  // namespace freeflight::deck
