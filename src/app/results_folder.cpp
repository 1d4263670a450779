#include "app/results_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <optional>
#include <utility>

#include "core/error.hpp"
#include "core/log.hpp"

namespace freeflight::app {

namespace fs = std::filesystem;

namespace {

// Absolute and free of "." and "..", symbolic links resolved as far as the path exists.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) r = fs::absolute(p).lexically_normal();
  if (r.filename().empty()) r = r.parent_path();  // "dir/" and "dir" are the same folder
  return r;
}

bool lies_inside(const fs::path& inner, const fs::path& outer) {
  const fs::path a = resolved(inner), b = resolved(outer);
  return std::mismatch(b.begin(), b.end(), a.begin(), a.end()).first == b.end();
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

std::size_t depth(const fs::path& p) { return std::size_t(std::distance(p.begin(), p.end())); }

// A folder that does not exist yet: the nearest existing folder above it must be a folder.
void check_can_be_made(const fs::path& dir) {
  for (fs::path up = fs::absolute(dir).parent_path(); !up.empty(); up = up.parent_path()) {
    std::error_code ec;
    const fs::file_status st = fs::status(up, ec);
    if (fs::exists(st)) {
      if (!fs::is_directory(st))
        throw InputError(fmt::format("{}: cannot make the results folder: {} is a file, not a folder",
                                     dir.string(), up.string()));
      return;
    }
    if (up == up.root_path()) return;
  }
}

}  // namespace

fs::path default_output_dir(const fs::path& deck) {
  return deck.parent_path() / (deck.stem().string() + "-results");
}

ResultsFolder::ResultsFolder(fs::path dir, FolderUse use, fs::path deck, const std::vector<fs::path>& inputs)
    : m_dir(std::move(dir)), m_use(use), m_deck(std::move(deck)) {
  std::error_code ec;
  const fs::file_status st = fs::status(m_dir, ec);
  if (!fs::exists(st)) {
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
      throw InputError(
          fmt::format("{}: cannot use it as the results folder: {}", m_dir.string(), ec.message()));
    check_can_be_made(m_dir);
    return;
  }
  if (!fs::is_directory(st)) throw InputError(fmt::format("{}: exists and is not a folder", m_dir.string()));
  const bool empty = fs::is_empty(m_dir, ec);
  if (ec)
    throw InputError(fmt::format("{}: cannot read the results folder: {}", m_dir.string(), ec.message()));
  if (empty) return;
  const std::optional<MarkerEntries> marker = read_marker(m_dir);
  if (!marker && m_use != FolderUse::fresh && has_unlisted_marker(m_dir))
    throw InputError(fmt::format(
        "{}: was written by an earlier freeflight version, whose marker does not list the files it wrote; "
        "freeflight cannot tell them from yours, so it neither clears nor continues this folder: remove it "
        "yourself, or write elsewhere with --output DIR",
        m_dir.string()));
  switch (m_use) {
    case FolderUse::restart:
      if (!marker)
        throw InputError(fmt::format(
            "{}: not a freeflight results folder to continue (no {} with freeflight's signature line); "
            "restart into a new folder with --output DIR",
            m_dir.string(), results_marker));
      break;
    case FolderUse::fresh:
      throw InputError(fmt::format(
          "{}: holds {}; use --force to replace them (it removes only the files freeflight wrote) or "
          "--output DIR to write elsewhere",
          m_dir.string(), marker ? "a previous run's results" : "other files"));
    case FolderUse::replace:
      if (!marker)
        throw InputError(fmt::format(
            "{}: is not empty and has no freeflight marker ({} with freeflight's signature line), so "
            "nothing in it is known to be freeflight's; refusing to clear it with --force (use --output DIR)",
            m_dir.string(), results_marker));
      for (const fs::path& in : inputs)
        if (lies_inside(in, m_dir))
          throw InputError(
              fmt::format("{}: an input of this run lies inside the results folder {}, which --force would "
                          "clear; move it "
                          "out, or write elsewhere with --output DIR",
                          in.string(), m_dir.string()));
      break;
  }
  m_earlier = *marker;
}

fs::path ResultsFolder::relative_inside(const fs::path& file) const {
  const fs::path rel =
      fs::absolute(file).lexically_normal().lexically_relative(fs::absolute(m_dir).lexically_normal());
  if (!stays_inside(rel))
    throw RunError(fmt::format("{}: lies outside the results folder {}; freeflight writes only inside it",
                               file.string(), m_dir.string()));
  return rel;
}

void ResultsFolder::record(const fs::path& file) {
  const fs::path rel = relative_inside(file);
  open();
  if (m_files.count(rel.generic_string())) return;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(m_dir / rel, ec)))
    throw RunError(fmt::format(
        "{}: is already there and freeflight did not write it; it is left as it is (move it away, or write "
        "elsewhere with --output DIR)",
        (m_dir / rel).string()));
  add(rel);
}

void ResultsFolder::add(const fs::path& rel) {
  // Folders on the way that are not there yet are freeflight's too.
  fs::path prefix;
  for (auto it = rel.begin(); std::next(it) != rel.end(); ++it) {
    prefix /= *it;
    if (m_folders.count(prefix.generic_string())) continue;
    std::error_code ec;
    if (fs::exists(fs::symlink_status(m_dir / prefix, ec))) continue;  // someone else's
    m_folders.insert(prefix.generic_string());
    m_marker.folder(prefix);
  }
  m_files.insert(rel.generic_string());
  m_marker.file(rel);
}

void ResultsFolder::open() {
  if (m_open) return;
  m_open = true;
  std::error_code ec;
  fs::create_directories(m_dir, ec);
  if (ec)
    throw InputError(fmt::format("{}: cannot make the results folder: {}", m_dir.string(), ec.message()));
  const bool continued = m_use == FolderUse::restart && !m_earlier.files.empty();
  if (m_use == FolderUse::replace && !m_earlier.files.empty()) clear_earlier_run();  // else nothing to clear
  m_marker = MarkerWriter(m_dir / results_marker, continued);
  m_marker.comment(
      fmt::format("{} of {} at {}", continued ? "restart" : "run", resolved(m_deck).string(), utc_now()));
  if (continued) {
    for (const fs::path& f : m_earlier.files) m_files.insert(f.generic_string());
    for (const fs::path& f : m_earlier.folders) m_folders.insert(f.generic_string());
  } else {
    // Folders of the earlier run that --force kept (they hold someone else's files) stay freeflight's.
    for (const fs::path& f : m_earlier.folders)
      if (fs::is_directory(fs::symlink_status(m_dir / f, ec))) {
        m_folders.insert(f.generic_string());
        m_marker.folder(f);
      }
  }
  const fs::path copy = m_dir / "case.toml";
  if (!continued || !fs::exists(copy, ec)) {
    record(copy);
    fs::copy_file(m_deck, copy, fs::copy_options::overwrite_existing, ec);
    if (ec) throw RunError(fmt::format("{}: cannot copy the deck there: {}", copy.string(), ec.message()));
  }
  const fs::path log_file = m_dir / run_log_name;
  const bool log_exists = continued && fs::exists(log_file, ec);
  record(log_file);
  log::open_run_log(log_file, log_exists);
  if (continued) log::run_log_line(fmt::format("---- restart at {}", utc_now()));
}

void ResultsFolder::clear_earlier_run() {
  std::size_t removed = 0;
  std::error_code ec;
  for (const fs::path& rel : m_earlier.files) {
    const fs::path p = m_dir / rel;
    // Only plain files: anything else under that name is not what freeflight wrote, and stays.
    if (!fs::is_regular_file(fs::symlink_status(p, ec))) continue;
    if (!fs::remove(p, ec) && ec)
      throw RunError(fmt::format("{}: --force cannot remove it: {}", p.string(), ec.message()));
    ++removed;
  }
  std::vector<fs::path> folders = m_earlier.folders;
  std::sort(folders.begin(), folders.end(),
            [](const fs::path& a, const fs::path& b) { return depth(a) > depth(b); });
  for (const fs::path& rel : folders) {
    const fs::path p = m_dir / rel;
    if (!fs::is_directory(fs::symlink_status(p, ec))) continue;
    if (fs::is_empty(p, ec) && !fs::remove(p, ec) && ec)
      throw RunError(fmt::format("{}: --force cannot remove it: {}", p.string(), ec.message()));
  }
  // What is left was not written by freeflight.
  std::vector<std::string> kept;
  for (auto it = fs::recursive_directory_iterator(m_dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::path rel = it->path().lexically_relative(m_dir);
    if (it->is_directory(ec) || rel == results_marker) continue;
    kept.push_back(rel.generic_string());
  }
  std::sort(kept.begin(), kept.end());
  log::info("--force: removed {} file(s) of the earlier run from {}", removed, m_dir.string());
  if (!kept.empty()) {
    std::string list;
    for (std::size_t i = 0; i < kept.size() && i < 10; ++i) list += (i ? ", " : "") + kept[i];
    if (kept.size() > 10) list += fmt::format(", and {} more", kept.size() - 10);
    log::info("--force: kept {} file(s) that freeflight did not write: {}", kept.size(), list);
  }
}

void adopt_into_marker(const fs::path& dir, const std::vector<fs::path>& folders,
                       const std::vector<fs::path>& files) {
  const std::optional<MarkerEntries> marker = read_marker(dir);
  if (!marker) return;
  std::set<std::string> files_known, folders_known;
  for (const fs::path& f : marker->files) files_known.insert(f.generic_string());
  for (const fs::path& f : marker->folders) folders_known.insert(f.generic_string());
  MarkerWriter w(dir / results_marker, true);
  for (const fs::path& f : folders) {
    const fs::path rel = f.lexically_normal().lexically_relative(dir.lexically_normal());
    if (stays_inside(rel) && folders_known.insert(rel.generic_string()).second) w.folder(rel);
  }
  for (const fs::path& f : files) {
    const fs::path rel = f.lexically_normal().lexically_relative(dir.lexically_normal());
    if (!stays_inside(rel) || files_known.count(rel.generic_string())) continue;
    files_known.insert(rel.generic_string());
    w.file(rel);
  }
}

}  // namespace freeflight::app
