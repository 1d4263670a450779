#pragma once
// A 64-bit FNV-1a hash: the checksum of checkpoint files and the fingerprint of a deck's physics. Not
// cryptographic: it catches torn writes, bit flips and a checkpoint of another case, not an adversary.
// Every change of a single byte changes the result (FNV-1a's per-byte step is a bijection).

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace freeflight {

class Fnv1a64 {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      m_h ^= p[i];
      m_h *= prime;
    }
  }
  void add(std::string_view s) { add(s.data(), s.size()); }
  std::uint64_t value() const { return m_h; }

 private:
  static constexpr std::uint64_t offset_basis = 14695981039346656037ull;
  static constexpr std::uint64_t prime = 1099511628211ull;
  std::uint64_t m_h = offset_basis;
};

inline std::uint64_t fnv1a64(std::string_view s) {
  Fnv1a64 h;
  h.add(s);
  return h.value();
}

}  // namespace freeflight
