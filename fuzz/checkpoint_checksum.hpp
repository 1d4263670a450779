#pragma once
// Checkpoints end in a checksum of every byte before it (coupling/checkpoint_file.hpp), so almost every
// mutated input is refused at the envelope and the payload parser behind it would go unexplored. The
// checkpoint targets therefore read each input twice: as it is, and with its last 8 bytes replaced by
// the checksum of the rest, as a file whose bytes were all written by a (buggy or hostile) writer.

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

#include "core/checksum.hpp"

namespace freeflight::fuzz {

inline std::string with_valid_checksum(std::span<const std::uint8_t> data) {
  std::string bytes(reinterpret_cast<const char*>(data.data()), data.size());
  if (bytes.size() < 8) return bytes;
  const std::uint64_t sum = fnv1a64(std::string_view(bytes).substr(0, bytes.size() - 8));
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
  return bytes;
}

// Calls read(bytes) with the input as it is, then with its checksum made valid.
template <class Read>
void as_is_and_with_valid_checksum(std::span<const std::uint8_t> data, Read&& read) {
  read(data);
  const std::string fixed = with_valid_checksum(data);
  read(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(fixed.data()), fixed.size()));
}

}  // namespace freeflight::fuzz
