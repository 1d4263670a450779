#pragma once
// Scratch folders and file contents for the coupling tests (runs write into real folders).

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

namespace freeflight::test {

// An empty folder <tmp>/<prefix><name>: each test file has its own prefix, so tests that CTest runs at
// the same time never share a folder.
inline std::filesystem::path scratch_dir(std::string_view prefix, const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / (std::string(prefix) + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The whole file, byte for byte.
inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline long count_lines(const std::filesystem::path& f) {
  const std::string s = slurp(f);
  return static_cast<long>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace freeflight::test
