#pragma once
// A CSV file written row by row: a header of column names, then rows of numbers at full precision
// (17 significant digits, so a history re-read gives the same doubles). Rank 0 only opens one. Every
// write is checked (core/output_file.hpp): a full disk throws WriteError with the system's reason.

#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "core/output_file.hpp"

namespace freeflight::io {

class CsvTable {
 public:
  CsvTable() = default;
  // Creates (truncates) `file` and writes the header. Throws WriteError when the file cannot be opened.
  CsvTable(const std::filesystem::path& file, std::vector<std::string> columns);
  // Opens an existing file for appending (restart), without writing the header again.
  static CsvTable append(const std::filesystem::path& file, std::vector<std::string> columns);

  bool is_open() const { return m_file.is_open(); }
  const std::vector<std::string>& columns() const { return m_columns; }
  // One row; its length must equal the number of columns.
  void row(std::span<const double> values);
  void row(std::initializer_list<double> values) {
    row(std::span<const double>(values.begin(), values.size()));
  }
  // The rows so far reach the file (tail -f, a kill -9); sync: and the disk (before a checkpoint).
  void flush();
  void sync();
  // Checked; the destructor closes unchecked (only after another error, or with nothing left buffered).
  void close() { m_file.close(); }

 private:
  OutputFile m_file;
  std::filesystem::path m_path;
  std::vector<std::string> m_columns;
};

// Reads a numeric CSV with a header line (tests and restarts). Throws std::runtime_error on a bad file.
struct CsvData {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 when absent
};
CsvData read_csv(const std::filesystem::path& file);

}  // namespace freeflight::io
