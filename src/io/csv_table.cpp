#include "io/csv_table.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"

namespace freeflight::io {

namespace {
std::FILE* open_or_throw(const std::filesystem::path& file, const char* mode) {
  std::FILE* f = std::fopen(file.c_str(), mode);
  if (!f) throw RunError(fmt::format("cannot open {} for writing", file.string()));
  return f;
}
}  // namespace

CsvTable::CsvTable(const std::filesystem::path& file, std::vector<std::string> columns)
    : m_file(open_or_throw(file, "w")), m_path(file), m_columns(std::move(columns)) {
  for (std::size_t c = 0; c < m_columns.size(); ++c)
    std::fprintf(m_file, "%s%s", c ? "," : "", m_columns[c].c_str());
  std::fputc('\n', m_file);
}

CsvTable CsvTable::append(const std::filesystem::path& file, std::vector<std::string> columns) {
  CsvTable t;
  t.m_file = open_or_throw(file, "a");
  t.m_path = file;
  t.m_columns = std::move(columns);
  return t;
}

CsvTable::CsvTable(CsvTable&& o) noexcept
    : m_file(std::exchange(o.m_file, nullptr)),
      m_path(std::move(o.m_path)),
      m_columns(std::move(o.m_columns)) {}

CsvTable& CsvTable::operator=(CsvTable&& o) noexcept {
  if (this != &o) {
    if (m_file) std::fclose(m_file);
    m_file = std::exchange(o.m_file, nullptr);
    m_path = std::move(o.m_path);
    m_columns = std::move(o.m_columns);
  }
  return *this;
}

CsvTable::~CsvTable() {
  if (m_file) std::fclose(m_file);
}

void CsvTable::row(std::span<const double> values) {
  if (values.size() != m_columns.size())
    throw std::logic_error(
        fmt::format("{}: row of {} values for {} columns", m_path.string(), values.size(), m_columns.size()));
  std::string line;
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c) line += ',';
    fmt::format_to(std::back_inserter(line), "{:.17g}", values[c]);
  }
  line += '\n';
  std::fputs(line.c_str(), m_file);
}

void CsvTable::flush() {
  if (m_file) std::fflush(m_file);
}

int CsvData::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == name) return static_cast<int>(c);
  return -1;
}

CsvData read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  CsvData d;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty file");
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) d.columns.push_back(cell);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    d.rows.push_back(std::move(row));
  }
  return d;
}

}  // namespace freeflight::io
