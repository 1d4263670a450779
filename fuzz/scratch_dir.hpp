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
  // Removes every file written for the current input. A target that writes one file of the same name
  // for every input need not call it: each write replaces the last.
  void clear();

 private:
  ScratchDir();
  std::filesystem::path m_path;
  std::vector<std::string> m_written;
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

// Whether `input` could make a reader open a path outside the scratch folder ("..", which from a folder
// under /dev/shm reaches /dev) or a device or kernel file that never ends or blocks (/dev, /proc, /sys),
// or spell one with TOML escapes (any backslash). Such inputs are skipped: a fuzz target must not read
// the devices of the machine it runs on. (Literal strings still give the deck code every character.)
bool names_system_paths(std::span<const std::uint8_t> input);

}  // namespace freeflight::fuzz
