#pragma once
// A file written with every write and close checked: a failure (ENOSPC on a full disk, EIO, a lost mount)
// throws WriteError naming the file and the system's reason ("No space left on device"), never passes in
// silence. And the atomic replacement that checkpoints use: write `<file>.tmp`, flush it to the disk,
// keep the old file as `<file>.prev`, rename the new one over `<file>`. At every moment `<file>` is a
// whole file, the old or the new one, so a kill -9 or a full disk never leaves a torn checkpoint.

#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string_view>

namespace freeflight {

enum class OpenMode { truncate, append };

class OutputFile {
 public:
  OutputFile() = default;
  // Throws WriteError when the file cannot be opened.
  explicit OutputFile(const std::filesystem::path& file, OpenMode mode = OpenMode::truncate);
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // closes without checking: only reached unclosed after another error

  bool is_open() const { return m_file != nullptr; }
  const std::filesystem::path& path() const { return m_path; }
  void write(const void* data, std::size_t bytes);
  void write(std::string_view s) { write(s.data(), s.size()); }
  // Hands the buffered bytes to the system (what `tail -f` and a kill -9 see).
  void flush();
  // flush, then fsync: the bytes are on the disk (survives a power cut).
  void sync();
  void close();

 private:
  std::FILE* m_file = nullptr;
  std::filesystem::path m_path;
};

// Writes `parts` one after the other as the whole of `file` (truncated), every write and the close checked.
void write_whole_file(const std::filesystem::path& file, std::initializer_list<std::string_view> parts);

// Throws WriteError "<file>: cannot <what>: <strerror(error)>".
[[noreturn]] void throw_write_error(const std::filesystem::path& file, const char* what, int error);

// The temporary a checkpoint is written to, and where the previous one is kept.
std::filesystem::path temporary_of(const std::filesystem::path& file);
std::filesystem::path previous_of(const std::filesystem::path& file);

// `tmp` (closed, synced) becomes `file`; the file it replaces, if any, becomes previous_of(file). `file`
// exists throughout. Throws WriteError (and leaves `file` as it was) on failure.
void replace_keeping_previous(const std::filesystem::path& tmp, const std::filesystem::path& file);

}  // namespace freeflight
