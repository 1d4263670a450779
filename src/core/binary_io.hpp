#pragma once
// Byte-level writing of binary files in either byte order, with optional Fortran unformatted record
// markers (a 4-byte length before and after each record), as Plot3D grid and solution files use.
// Header-only; shared by grid/ (Plot3D grids) and io/ (Plot3D solutions).

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

#include "core/error.hpp"

namespace freeflight {

enum class ByteOrder { little, big };

inline constexpr ByteOrder native_byte_order =
    std::endian::native == std::endian::little ? ByteOrder::little : ByteOrder::big;

// Reverses the bytes of a trivially copyable value of size 4 or 8.
template <class T>
T byte_swapped(T v) {
  static_assert(std::is_trivially_copyable_v<T> && (sizeof(T) == 4 || sizeof(T) == 8));
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// Decodes a value stored with byte order `order` at p.
template <class T>
T load_value(const unsigned char* p, ByteOrder order) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return order == native_byte_order ? v : byte_swapped(v);
}

// Appends values to an in-memory buffer; records are opened and closed explicitly.
class BinaryWriter {
 public:
  BinaryWriter(ByteOrder order, bool record_markers) : m_order(order), m_markers(record_markers) {}

  template <class T>
  void put(T v) {
    if (m_order != native_byte_order) v = byte_swapped(v);
    const auto* p = reinterpret_cast<const char*>(&v);
    m_buffer.append(p, sizeof(T));
  }
  // A Fortran record: a placeholder length now, patched by end_record().
  void begin_record() {
    if (!m_markers) return;
    m_record_start = m_buffer.size();
    put(std::int32_t{0});
  }
  void end_record() {
    if (!m_markers) return;
    const std::size_t bytes = m_buffer.size() - m_record_start - 4;
    if (bytes > 0x7fffffffu)
      throw RunError("a Fortran record over 2 GiB cannot be written with 4-byte record markers");
    std::int32_t len = static_cast<std::int32_t>(bytes);
    if (m_order != native_byte_order) len = byte_swapped(len);
    std::memcpy(m_buffer.data() + m_record_start, &len, 4);
    put(static_cast<std::int32_t>(bytes));
  }
  const std::string& buffer() const { return m_buffer; }

 private:
  ByteOrder m_order;
  bool m_markers;
  std::size_t m_record_start = 0;
  std::string m_buffer;
};

}  // namespace freeflight
