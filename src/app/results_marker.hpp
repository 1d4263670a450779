#pragma once
// The marker freeflight leaves in every results folder it makes: `freeflight-run.txt`, a signature line
// that a stray file of that name would not have, then one line per file (and folder) freeflight wrote
// there, added before the file is created and flushed at once, so that a run killed at any moment leaves
// a complete list. `run --force` removes what the list names and nothing else.
//
//   freeflight results folder, marker format 2
//   # run of /home/me/ramp.toml at 2026-12-16 14:52:44 UTC
//   file case.toml
//   folder flow_000100
//   file flow_000100/flow_000100_0.vts
//
// Paths are relative to the folder, '/'-separated; `folder` lines name folders freeflight made.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/output_file.hpp"

namespace freeflight::app {

inline constexpr const char* results_marker = "freeflight-run.txt";
inline constexpr std::string_view marker_signature = "freeflight results folder, marker format 2";

struct MarkerEntries {
  std::vector<std::filesystem::path> files;    // relative to the folder
  std::vector<std::filesystem::path> folders;  // relative to the folder
};

// The entries of `dir`'s marker; nullopt when there is no marker or its first line is not the signature
// (a file of that name that freeflight did not write, or one of an older version). Throws InputError for
// an entry that would leave the folder (absolute, or with "..").
std::optional<MarkerEntries> read_marker(const std::filesystem::path& dir);

// Whether `dir` holds the marker of a freeflight version before format 2 (one "run of <deck> at <time>"
// line per run, no list of files): its files cannot be told from anyone else's.
bool has_unlisted_marker(const std::filesystem::path& dir);

// A relative path that stays inside its folder: not empty, not absolute, no "." or ".." component, no
// line break (it must fit on one marker line).
bool stays_inside(const std::filesystem::path& relative);

// Appends to a marker, one flushed line at a time. Throws RunError when it cannot write.
class MarkerWriter {
 public:
  MarkerWriter() = default;
  // A fresh marker (signature first) or, with `append`, the end of an existing one. Every write is
  // checked (core/output_file.hpp): a full disk stops the run before the file it would have listed.
  MarkerWriter(const std::filesystem::path& file, bool append);

  void comment(std::string_view text);
  void file(const std::filesystem::path& relative);
  void folder(const std::filesystem::path& relative);

 private:
  void line(std::string_view kind, std::string_view text);
  OutputFile m_file;
};

}  // namespace freeflight::app
