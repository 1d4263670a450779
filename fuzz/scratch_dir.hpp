#pragma once
// The files one fuzz input becomes. Every reader under fuzzing takes a path, so each input is written to
// a private temporary folder (under /dev/shm when it exists: no disk traffic at 10^5 inputs a minute),
// read from there, and removed before the next input. Nothing outside that folder is written.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace freeflight::fuzz {

class ScratchDir {
 public:
  // The process's folder, created on first use and removed at exit.
  static ScratchDir& instance();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return m_path; }
  // Writes `bytes` to the file `name` (a plain file name) in the folder; returns its path.
  std::filesystem::path write(std::string_view name, std::span<const std::uint8_t> bytes);
  // Removes every file written for the current input (and anything a reader left beside them).
  void clear();

 private:
  ScratchDir();
  std::filesystem::path m_path;
};

// One fuzz input as several files (a deck with its includes, grids and tables): a main part, then parts
// each introduced by a line "%%file NAME" (NAME of letters, digits, '.', '_', '-'). Parts with a bad
// name are dropped; a later part of the same name replaces an earlier one.
struct FilePart {
  std::string name;
  std::span<const std::uint8_t> bytes;
};
struct Bundle {
  std::span<const std::uint8_t> main;
  std::vector<FilePart> files;
};
Bundle split_bundle(std::span<const std::uint8_t> input);

// Whether `input` holds text that could make a reader open a path outside the scratch folder that never
// ends or blocks (/dev, /proc, /sys) or spell one with TOML's \u escapes. Such inputs are skipped: the
// fuzz targets must not read devices of the machine they run on.
bool names_system_paths(std::span<const std::uint8_t> input);

}  // namespace freeflight::fuzz
