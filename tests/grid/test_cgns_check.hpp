#pragma once
// Runs the CGNS library's own checker, cgnscheck (Debian cgns-convert, installed by scripts/install-deps),
// on a file: the independent reader of the CGNS tests (ParaView is not on the test machines).

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace freeflight::test {

inline bool have_cgnscheck() { return std::system("command -v cgnscheck >/dev/null 2>&1") == 0; }

// cgnscheck's whole report on `file` (warnings at level 3, the most), or nothing when it did not run.
inline std::optional<std::string> cgnscheck_report(const std::filesystem::path& file) {
  const std::string cmd = "cgnscheck -w3 '" + file.string() + "' 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return std::nullopt;
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  if (pclose(p) != 0) out += "\n(cgnscheck exited with an error)";
  return out;
}

// The report's ERROR and WARNING lines, less the warning "not a CGNS data-name identifier", which SIDS
// allows (user-defined names: "Iblank", "VelocityRelativeX"); how many of those there were goes to
// `user_names`, so a test can still count them.
inline std::vector<std::string> cgnscheck_findings(const std::string& report, int* user_names = nullptr) {
  std::vector<std::string> out;
  int users = 0;
  std::size_t at = 0;
  while (at < report.size()) {
    std::size_t end = report.find('\n', at);
    if (end == std::string::npos) end = report.size();
    const std::string line = report.substr(at, end - at);
    if (line.find("not a CGNS data-name identifier") != std::string::npos)
      ++users;
    else if (line.find("ERROR") != std::string::npos || line.find("WARNING") != std::string::npos ||
             line.find("cgnscheck exited with an error") != std::string::npos)
      out.push_back(line);
    at = end + 1;
  }
  if (user_names) *user_names = users;
  return out;
}

}  // namespace freeflight::test
