#include "io/csv_table.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"

namespace freeflight::io {

CsvTable::CsvTable(const std::filesystem::path& file, std::vector<std::string> columns)
    : m_file(file), m_path(file), m_columns(std::move(columns)) {
  std::string head;
  for (std::size_t c = 0; c < m_columns.size(); ++c) head += (c ? "," : "") + m_columns[c];
  head += '\n';
  m_file.write(head);
}

CsvTable CsvTable::append(const std::filesystem::path& file, std::vector<std::string> columns) {
  CsvTable t;
  t.m_file = OutputFile(file, OpenMode::append);
  t.m_path = file;
  t.m_columns = std::move(columns);
  return t;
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
  m_file.write(line);
}

void CsvTable::flush() {
  if (m_file.is_open()) m_file.flush();
}

void CsvTable::sync() {
  if (m_file.is_open()) m_file.sync();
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
