#include "core/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.hpp"

namespace freeflight {

void throw_write_error(const std::filesystem::path& file, const char* what, int error) {
  throw WriteError(fmt::format("{}: cannot {}: {}", file.string(), what, std::strerror(error)));
}

OutputFile::OutputFile(const std::filesystem::path& file, OpenMode mode)
    : m_file(std::fopen(file.c_str(), mode == OpenMode::append ? "ab" : "wb")), m_path(file) {
  if (!m_file) throw_write_error(file, "open it for writing", errno);
}

OutputFile::OutputFile(OutputFile&& o) noexcept
    : m_file(std::exchange(o.m_file, nullptr)), m_path(std::move(o.m_path)) {}

OutputFile& OutputFile::operator=(OutputFile&& o) noexcept {
  if (this != &o) {
    if (m_file) std::fclose(m_file);
    m_file = std::exchange(o.m_file, nullptr);
    m_path = std::move(o.m_path);
  }
  return *this;
}

OutputFile::~OutputFile() {
  if (m_file) std::fclose(m_file);
}

void OutputFile::write(const void* data, std::size_t bytes) {
  if (bytes == 0) return;
  errno = 0;
  if (std::fwrite(data, 1, bytes, m_file) != bytes) throw_write_error(m_path, "write", errno ? errno : EIO);
}

void OutputFile::flush() {
  errno = 0;
  if (std::fflush(m_file) != 0) throw_write_error(m_path, "write", errno ? errno : EIO);
}

void OutputFile::sync() {
  flush();
  // A device (a test's /dev/full, a pipe) cannot be synced and needs not be: only files are.
  if (::fsync(fileno(m_file)) != 0 && errno != EINVAL && errno != ENOTSUP && errno != EROFS)
    throw_write_error(m_path, "write", errno);
}

void OutputFile::close() {
  if (!m_file) return;
  errno = 0;
  const int rc = std::fclose(std::exchange(m_file, nullptr));
  if (rc != 0) throw_write_error(m_path, "write", errno ? errno : EIO);
}

void write_whole_file(const std::filesystem::path& file, std::initializer_list<std::string_view> parts) {
  OutputFile out(file);
  for (std::string_view p : parts) out.write(p);
  out.close();
}

std::filesystem::path temporary_of(const std::filesystem::path& file) { return file.string() + ".tmp"; }
std::filesystem::path previous_of(const std::filesystem::path& file) { return file.string() + ".prev"; }

namespace {
// So that the renames themselves survive a power cut; a failure here changes nothing already done.
void sync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

void replace_keeping_previous(const std::filesystem::path& tmp, const std::filesystem::path& file) {
  const std::filesystem::path prev = previous_of(file);
  std::error_code ec;
  if (std::filesystem::exists(file, ec)) {
    // A hard link keeps `file` in place while the previous one is set aside: there is no moment
    // without a checkpoint. Where links are not supported, a copy does the same.
    std::filesystem::remove(prev, ec);
    if (::link(file.c_str(), prev.c_str()) != 0) {
      std::filesystem::copy_file(file, prev, std::filesystem::copy_options::overwrite_existing, ec);
      if (ec) throw_write_error(prev, "keep the previous checkpoint", ec.value());
    }
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) throw_write_error(file, "replace it", errno);
  sync_directory(file.parent_path());
}

}  // namespace freeflight
