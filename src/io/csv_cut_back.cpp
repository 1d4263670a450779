#include "io/csv_cut_back.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <system_error>

#include "core/error.hpp"
#include "core/output_file.hpp"

namespace freeflight::io {

void cut_csv_back(const std::filesystem::path& file, const std::vector<std::string>& columns, double last_key,
                  const std::string& what, bool require_row) {
  std::string header;
  for (std::size_t c = 0; c < columns.size(); ++c) header += (c ? "," : "") + columns[c];
  std::string text;
  {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw RunError(fmt::format("{}: cannot read the {} to continue it", file.string(), what));
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Only whole lines count: a last line without its newline was cut by a kill in mid-write.
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) break;
    lines.push_back(text.substr(at, nl - at));
    at = nl + 1;
  }
  if (lines.empty() || lines.front() != header)
    throw RunError(fmt::format("{}: {}", file.string(),
                               lines.empty() ? fmt::format("holds no {} header to continue", what)
                                             : fmt::format("its columns differ from this run's {} (units or "
                                                           "bodies changed since the checkpoint?)",
                                                           what)));
  std::string body = header + '\n';
  bool kept = false;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const std::string& line = lines[l];
    if (line.empty()) continue;
    if (std::size_t(std::count(line.begin(), line.end(), ',')) + 1 != columns.size()) break;  // torn
    // Rows are written with 17 significant digits, so a key reads back as the exact double.
    if (std::strtod(line.c_str(), nullptr) > last_key) break;
    body += line + '\n';
    kept = true;
  }
  if (!kept && require_row)
    throw RunError(fmt::format("{}: has no row up to the checkpoint's {}; the {} cannot be continued",
                               file.string(), last_key, what));
  const std::filesystem::path tmp = temporary_of(file);
  OutputFile out(tmp);
  out.write(body);
  out.sync();
  out.close();
  replace_keeping_previous(tmp, file);
  std::error_code ec;
  std::filesystem::remove(previous_of(file), ec);  // the rows are all in the new file
}

}  // namespace freeflight::io
