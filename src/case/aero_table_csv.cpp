#include "case/aero_table_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace freeflight::deck {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// A CSV file read line by line, with the header's columns, for located messages.
class CsvReader {
 public:
  explicit CsvReader(const std::filesystem::path& file) : m_file(file), m_in(file) {
    if (!m_in) throw InputError(fmt::format("{}: cannot read the aero table", file.string()));
    std::vector<std::string> cells;
    if (!next(cells)) fail("the file is empty; expected a header line of column names");
    m_header_line = m_line;
    m_columns = cells;
  }

  const std::vector<std::string>& columns() const { return m_columns; }
  int header_line() const { return m_header_line; }
  int line() const { return m_line; }

  // The next data line's cells; false at the end.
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

  [[noreturn]] void fail(const std::string& what) const { fail_at(m_line, what); }
  [[noreturn]] void fail_at(int line, const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", m_file.string(), line, what));
  }
  [[noreturn]] void fail_file(const std::string& what) const {
    throw InputError(fmt::format("{}: {}", m_file.string(), what));
  }

  double number(const std::string& cell, const std::string& column) const {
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
  std::vector<std::string> m_columns;
  int m_line = 0;
  int m_header_line = 0;
};

// Column positions by name, checked against the allowed and required sets.
std::map<std::string, int> column_map(const CsvReader& r, const std::vector<std::string>& allowed,
                                      const std::vector<std::string>& required, const std::string& layout) {
  std::map<std::string, int> pos;
  for (std::size_t i = 0; i < r.columns().size(); ++i) {
    const std::string& c = r.columns()[i];
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || a == c;
    if (!ok) r.fail_at(r.header_line(), fmt::format("unknown column '{}'; expected {}", c, layout));
    if (pos.count(c)) r.fail_at(r.header_line(), fmt::format("column '{}' appears twice", c));
    pos[c] = static_cast<int>(i);
  }
  for (const std::string& c : required)
    if (!pos.count(c)) r.fail_at(r.header_line(), fmt::format("missing column '{}'; expected {}", c, layout));
  return pos;
}

void check_row_length(const CsvReader& r, const std::vector<std::string>& cells) {
  if (cells.size() != r.columns().size())
    r.fail(fmt::format("found {} values, expected {} (one per column of the header on line {})", cells.size(),
                       r.columns().size(), r.header_line()));
}

const std::string coefficient_layout =
    "mach, alpha_deg (or alpha_rad), CA, CN, Cm, and optionally CY, Cl, Cn, Clp, Cmq, Cnr";
const std::string damping_layout = "mach, Clp, Cmq, Cnr";

// Reads the coefficients; returns whether the file had damping columns.
bool read_coefficients(const std::filesystem::path& file, motion::AeroTable& t) {
  CsvReader r(file);
  const bool has_deg = std::find(r.columns().begin(), r.columns().end(), "alpha_deg") != r.columns().end();
  const bool has_rad = std::find(r.columns().begin(), r.columns().end(), "alpha_rad") != r.columns().end();
  if (has_deg && has_rad) r.fail_at(r.header_line(), "both alpha_deg and alpha_rad; expected one of them");
  const std::string alpha_col = has_rad ? "alpha_rad" : "alpha_deg";
  const auto pos = column_map(
      r, {"mach", "alpha_deg", "alpha_rad", "CA", "CN", "CY", "Cl", "Cm", "Cn", "Clp", "Cmq", "Cnr"},
      {"mach", alpha_col, "CA", "CN", "Cm"}, coefficient_layout);
  const int n_damping = static_cast<int>(pos.count("Clp") + pos.count("Cmq") + pos.count("Cnr"));
  if (n_damping != 0 && n_damping != 3)
    r.fail_at(r.header_line(),
              "some but not all of Clp, Cmq, Cnr; expected all three damping columns or none");
  const bool damping = n_damping == 3;
  const double alpha_scale = has_rad ? 1.0 : constants::deg;
  const auto value = [&](const std::vector<std::string>& cells, const std::string& name) {
    const auto it = pos.find(name);
    return it == pos.end() ? 0.0 : r.number(cells[it->second], name);
  };

  t = motion::AeroTable{};
  std::vector<double> alphas_of_group;  // angles of the current Mach group, in the file's unit
  std::vector<double> first_alphas;
  int first_group_line = 0;
  int previous_line = 0;
  motion::AeroDamping group_damping;
  std::vector<std::string> cells;
  while (r.next(cells)) {
    check_row_length(r, cells);
    const double mach = value(cells, "mach");
    const double alpha = value(cells, alpha_col);
    if (mach < 0.0) r.fail(fmt::format("mach: found {}, expected a Mach number >= 0", cells[pos.at("mach")]));
    const double alpha_rad = alpha * alpha_scale;
    if (alpha_rad < 0.0 || alpha_rad > constants::pi * (1 + 1e-12))
      r.fail(fmt::format("{}: found {}, expected a total angle of attack from 0 to {}", alpha_col,
                         cells[pos.at(alpha_col)], has_rad ? "pi" : "180"));
    const motion::AeroDamping d{value(cells, "Clp"), value(cells, "Cmq"), value(cells, "Cnr")};

    const bool new_group = t.mach.empty() || mach != t.mach.back();
    if (new_group) {
      if (!t.mach.empty()) {
        if (mach < t.mach.back())
          r.fail(fmt::format("mach {} after mach {}: expected rows grouped by Mach in increasing order", mach,
                             t.mach.back()));
        if (alphas_of_group != first_alphas)
          r.fail_at(previous_line, fmt::format("non-rectangular grid: the group of mach {} ends here with {} "
                                               "angles, expected the {} angles of mach {} (from line {})",
                                               t.mach.back(), alphas_of_group.size(), first_alphas.size(),
                                               t.mach.front(), first_group_line));
      }
      t.mach.push_back(mach);
      if (damping) {
        t.damping_mach.push_back(mach);
        t.damping.push_back(d);
      }
      group_damping = d;
      alphas_of_group.clear();
    } else {
      if (!(alpha > alphas_of_group.back()))
        r.fail(
            fmt::format("{} {} after {} at mach {}: expected strictly increasing angles within a Mach group",
                        alpha_col, alpha, alphas_of_group.back(), mach));
      // Adjacent doubles in degrees can round to one double in radians, the unit the table holds.
      if (!(alpha * alpha_scale > alphas_of_group.back() * alpha_scale))
        r.fail(
            fmt::format("{} {} after {} at mach {}: the same angle in radians ({:.17g}); expected angles "
                        "that differ after conversion",
                        alpha_col, alpha, alphas_of_group.back(), mach, alpha * alpha_scale));
      if (damping && (d.Clp != group_damping.Clp || d.Cmq != group_damping.Cmq || d.Cnr != group_damping.Cnr))
        r.fail(
            fmt::format("Clp, Cmq, Cnr differ from the first row of mach {}: expected damping that depends "
                        "on Mach only (or a separate damping file)",
                        mach));
    }
    if (t.mach.size() > 1 && alphas_of_group.size() < first_alphas.size() &&
        alpha != first_alphas[alphas_of_group.size()])
      r.fail(fmt::format("non-rectangular grid: {} {} at mach {}, expected {} as at mach {} (from line {})",
                         alpha_col, alpha, mach, first_alphas[alphas_of_group.size()], t.mach.front(),
                         first_group_line));
    if (t.mach.size() > 1 && alphas_of_group.size() >= first_alphas.size())
      r.fail(fmt::format("non-rectangular grid: more angles at mach {} than the {} of mach {} (from line {})",
                         mach, first_alphas.size(), t.mach.front(), first_group_line));
    alphas_of_group.push_back(alpha);
    if (t.mach.size() == 1) {
      if (first_alphas.empty()) first_group_line = r.line();
      first_alphas.push_back(alpha);
    }
    previous_line = r.line();
    t.coefficients.push_back({value(cells, "CA"), value(cells, "CN"), value(cells, "CY"), value(cells, "Cl"),
                              value(cells, "Cm"), value(cells, "Cn")});
  }
  if (t.mach.empty()) r.fail_file("no data rows after the header; expected at least one");
  if (alphas_of_group != first_alphas)
    r.fail(fmt::format(
        "non-rectangular grid: the last group (mach {}) has {} angles, expected the {} of mach {} "
        "(from line {})",
        t.mach.back(), alphas_of_group.size(), first_alphas.size(), t.mach.front(), first_group_line));
  for (double a : first_alphas) t.alpha_total.push_back(a * alpha_scale);
  motion::validate(t);  // cannot fail after the checks above; guards the invariants of AeroTable
  return damping;
}

}  // namespace

void read_aero_damping(const std::filesystem::path& file, motion::AeroTable& t) {
  CsvReader r(file);
  const auto pos =
      column_map(r, {"mach", "Clp", "Cmq", "Cnr"}, {"mach", "Clp", "Cmq", "Cnr"}, damping_layout);
  t.damping_mach.clear();
  t.damping.clear();
  std::vector<std::string> cells;
  while (r.next(cells)) {
    check_row_length(r, cells);
    const double mach = r.number(cells[pos.at("mach")], "mach");
    if (mach < 0.0) r.fail(fmt::format("mach: found {}, expected a Mach number >= 0", cells[pos.at("mach")]));
    if (!t.damping_mach.empty() && !(mach > t.damping_mach.back()))
      r.fail(fmt::format("mach {} after mach {}: expected strictly increasing Mach numbers", mach,
                         t.damping_mach.back()));
    t.damping_mach.push_back(mach);
    t.damping.push_back({r.number(cells[pos.at("Clp")], "Clp"), r.number(cells[pos.at("Cmq")], "Cmq"),
                         r.number(cells[pos.at("Cnr")], "Cnr")});
  }
  if (t.damping_mach.empty()) r.fail_file("no data rows after the header; expected at least one");
}

motion::AeroTable read_aero_table(const std::filesystem::path& coefficients_csv) {
  motion::AeroTable t;
  read_coefficients(coefficients_csv, t);
  return t;
}

motion::AeroTable read_aero_table(const std::filesystem::path& coefficients_csv,
                                  const std::filesystem::path& damping_csv) {
  motion::AeroTable t;
  if (read_coefficients(coefficients_csv, t))
    throw InputError(
        fmt::format("{}: has damping columns Clp, Cmq, Cnr and a damping file {} is given too; "
                    "expected the damping in one place",
                    coefficients_csv.string(), damping_csv.string()));
  read_aero_damping(damping_csv, t);
  motion::validate(t);
  return t;
}

}  // namespace freeflight::deck
