#pragma once
// The envelope every checkpoint shares (flow and trajectory), so that a restart can trust what it reads:
//
//   "FFCHKPT\n"  8 bytes   magic
//   kind         u32       CheckpointKind (a flow run refuses a trajectory checkpoint, and back)
//   version      u32       of the kind's payload: a new field is appended and read when version >= N
//   size         u64       payload bytes
//   payload                CheckpointMeta, then the kind's own data
//   checksum     u64       FNV-1a 64 (core/checksum.hpp) of every byte before it
//
// Little-endian hosts (as motion/state_io.hpp). The meta part carries the step and time, whether the run
// had finished (and why), and the deck entries (coupling/deck_fingerprint.hpp) with their fingerprint,
// so a restart from a checkpoint of another deck is refused naming what differs.
//
// Writing is atomic (core/output_file.hpp): `<file>.tmp`, fsync, the old file kept as `<file>.prev`, the
// new one renamed over `<file>`. Reading falls back to `<file>.prev` when `<file>` is damaged.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "coupling/deck_fingerprint.hpp"

namespace freeflight::coupling {

// Counters beyond this are refused as corrupt (10^15 steps is beyond any run).
inline constexpr std::int64_t max_checkpoint_step = 1'000'000'000'000'000;

enum class CheckpointKind : std::uint32_t { flow = 1, trajectory = 2 };
const char* to_string(CheckpointKind k);

struct CheckpointMeta {
  std::int64_t step = 0;    // steps done
  double time = 0.0;        // at the end of them
  std::string stop_reason;  // why the run ended ("end time", "ground", ...); empty: it had not
  std::uint64_t fingerprint = 0;
  std::vector<DeckEntry> deck;
};

// Appends values as their bytes.
class ByteWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof(T));
  }
  void bytes(const void* p, std::size_t n) { m_bytes.append(static_cast<const char*>(p), n); }
  void text(std::string_view s);
  void doubles(std::span<const double> v);
  std::string& buffer() { return m_bytes; }

 private:
  std::string m_bytes;
};

// Reads what ByteWriter wrote; throws InputError "<file>: <what> is out of range / truncated".
class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::filesystem::path file) : m_bytes(bytes), m_file(std::move(file)) {}
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    bytes(&v, sizeof(T));
    return v;
  }
  // A count, refused unless 0 <= n <= max (a corrupt count never allocates gigabytes).
  std::uint64_t count(std::uint64_t max, const char* what);
  void bytes(void* p, std::size_t n);
  std::string text();
  std::vector<double> doubles();
  void skip_doubles();
  bool at_end() const { return m_pos == m_bytes.size(); }
  [[noreturn]] void corrupt(const std::string& what) const;

 private:
  std::string_view m_bytes;
  std::size_t m_pos = 0;
  std::filesystem::path m_file;
};

void write_meta(ByteWriter& w, const CheckpointMeta& m);
CheckpointMeta read_meta(ByteReader& r);

// Writes the envelope around `payload` atomically. Throws WriteError (the old checkpoint intact).
void write_checkpoint_file(const std::filesystem::path& file, CheckpointKind kind, std::uint32_t version,
                           std::string_view payload);

struct OpenedCheckpoint {
  std::filesystem::path file;  // the one read: `file`, or its .prev when `file` was damaged
  std::uint32_t version = 0;
  std::string payload;
};
// Throws InputError when neither the file nor its .prev is a sound checkpoint of `kind` with a version
// up to `max_version`, naming what is wrong (missing, another kind, damaged, from a newer freeflight).
OpenedCheckpoint open_checkpoint(const std::filesystem::path& file, CheckpointKind kind,
                                 std::uint32_t max_version);

}  // namespace freeflight::coupling
