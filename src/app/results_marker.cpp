#include "app/results_marker.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <utility>

#include "core/error.hpp"

namespace freeflight::app {

namespace fs = std::filesystem;

bool stays_inside(const fs::path& relative) {
  if (relative.empty() || relative.is_absolute() || relative.has_root_name()) return false;
  for (const fs::path& part : relative) {
    const std::string s = part.string();
    if (s.empty() || s == "." || s == "..") return false;
  }
  const std::string s = relative.string();
  return s.find('\n') == std::string::npos && s.find('\r') == std::string::npos;
}

std::optional<MarkerEntries> read_marker(const fs::path& dir) {
  const fs::path file = dir / results_marker;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line) || line != marker_signature) return std::nullopt;
  MarkerEntries e;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line.front() == '#') continue;
    const std::size_t space = line.find(' ');
    const std::string kind = line.substr(0, space);
    const fs::path rel = space == std::string::npos ? fs::path() : fs::path(line.substr(space + 1));
    if ((kind != "file" && kind != "folder") || !stays_inside(rel))
      throw InputError(
          fmt::format("{}:{}: \"{}\" is not a line freeflight writes (expected \"file NAME\" or "
                      "\"folder NAME\" inside the folder); the marker was changed by hand",
                      file.string(), number, line));
    (kind == "file" ? e.files : e.folders).push_back(rel);
  }
  return e;
}

bool has_unlisted_marker(const fs::path& dir) {
  std::ifstream in(dir / results_marker);
  std::string line;
  return in && std::getline(in, line) &&
         (line.rfind("run of ", 0) == 0 || line.rfind("restarted of ", 0) == 0);
}

MarkerWriter::MarkerWriter(const fs::path& file, bool append)
    : m_file(file, append ? OpenMode::append : OpenMode::truncate) {
  if (!append) line(marker_signature, "");
}

void MarkerWriter::comment(std::string_view text) { line("#", text); }
void MarkerWriter::file(const fs::path& relative) { line("file", relative.generic_string()); }
void MarkerWriter::folder(const fs::path& relative) { line("folder", relative.generic_string()); }

void MarkerWriter::line(std::string_view kind, std::string_view text) {
  // Flushed line by line: a run killed after this line still lists the file it was about to write.
  m_file.write(text.empty() ? fmt::format("{}\n", kind) : fmt::format("{} {}\n", kind, text));
  m_file.flush();
}

}  // namespace freeflight::app
