#pragma once
// A binary file of Fortran unformatted sequential records (what Plot3D readers expect of a q file): each
// record is its byte count (4 bytes), the data, the byte count again, in the machine's byte order. Every
// write and the close are checked (core/output_file.hpp): a full disk is a WriteError with its reason.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/output_file.hpp"

namespace freeflight::io {

class FortranRecordFile {
 public:
  explicit FortranRecordFile(const std::filesystem::path& p) : m_f(p) {}
  template <class T>
  void record(const std::vector<T>& v) {
    const std::uint32_t bytes = static_cast<std::uint32_t>(v.size() * sizeof(T));
    m_f.write(&bytes, 4);
    m_f.write(v.data(), v.size() * sizeof(T));
    m_f.write(&bytes, 4);
  }
  void close() { m_f.close(); }

 private:
  OutputFile m_f;
};

}  // namespace freeflight::io
