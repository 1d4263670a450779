#include "scratch_dir.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace freeflight::fuzz {

namespace {

std::filesystem::path make_private_dir() {
  std::error_code ec;
  const std::filesystem::path base =
      std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0
          ? std::filesystem::path("/dev/shm")
          : std::filesystem::temp_directory_path();
  std::string pattern = (base / "freeflight-fuzz-XXXXXX").string();
  if (!::mkdtemp(pattern.data()))
    throw std::runtime_error("fuzz: cannot create a scratch folder in " + base.string());
  return pattern;
}

bool valid_part_name(std::string_view n) {
  if (n.empty() || n.size() > 64 || n == "." || n == "..") return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  });
}

bool contains(std::span<const std::uint8_t> s, std::string_view what) {
  return std::search(s.begin(), s.end(), what.begin(), what.end(),
                     [](std::uint8_t a, char b) { return char(a) == b; }) != s.end();
}

}  // namespace

ScratchDir& ScratchDir::instance() {
  static ScratchDir dir;
  return dir;
}

ScratchDir::ScratchDir() : m_path(make_private_dir()) {}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(m_path, ec);
}

std::filesystem::path ScratchDir::write(std::string_view name, std::span<const std::uint8_t> bytes) {
  const std::filesystem::path file = m_path / name;
  if (std::find(m_written.begin(), m_written.end(), name) == m_written.end()) m_written.emplace_back(name);
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) throw std::runtime_error("fuzz: cannot write " + file.string());
  const bool ok = bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("fuzz: cannot write " + file.string());
  return file;
}

void ScratchDir::clear() {
  // Only what was written: listing the folder each time would cost more than the reading it serves.
  for (const std::string& name : m_written) ::unlink((m_path / name).c_str());
  m_written.clear();
}

Bundle split_bundle(std::span<const std::uint8_t> input) {
  constexpr std::string_view marker = "\n%%file ";
  Bundle b;
  auto find_marker = [&](std::size_t from) {
    const auto it = std::search(input.begin() + std::ptrdiff_t(from), input.end(), marker.begin(),
                                marker.end(), [](std::uint8_t a, char c) { return char(a) == c; });
    return std::size_t(it - input.begin());
  };
  std::size_t at = find_marker(0);
  b.main = input.first(at);
  while (at < input.size()) {
    const std::size_t name_begin = at + marker.size();
    std::size_t name_end = name_begin;
    while (name_end < input.size() && input[name_end] != '\n') ++name_end;
    const std::size_t body_begin = std::min(name_end + 1, input.size());
    const std::size_t next = find_marker(name_end);
    const std::string name(input.begin() + std::ptrdiff_t(name_begin),
                           input.begin() + std::ptrdiff_t(name_end));
    if (valid_part_name(name)) {
      const auto body = input.subspan(body_begin, next - body_begin);
      auto same =
          std::find_if(b.files.begin(), b.files.end(), [&](const FilePart& p) { return p.name == name; });
      if (same != b.files.end())
        same->bytes = body;
      else
        b.files.push_back({name, body});
    }
    at = next;
  }
  return b;
}

bool names_system_paths(std::span<const std::uint8_t> input) {
  for (std::string_view s : {"..", "/dev", "/proc", "/sys", "\\"})
    if (contains(input, s)) return true;
  return false;
}

}  // namespace freeflight::fuzz
