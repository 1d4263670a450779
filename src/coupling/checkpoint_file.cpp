#include "coupling/checkpoint_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/checksum.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/output_file.hpp"

namespace freeflight::coupling {

namespace {

constexpr char magic[8] = {'F', 'F', 'C', 'H', 'K', 'P', 'T', '\n'};
constexpr std::size_t envelope_head = 8 + 4 + 4 + 8;
constexpr std::size_t envelope_bytes = envelope_head + 8;
constexpr std::uint64_t max_entries = 1u << 20;

}  // namespace

const char* to_string(CheckpointKind k) { return k == CheckpointKind::flow ? "flow" : "trajectory"; }

void ByteWriter::text(std::string_view s) {
  value<std::uint64_t>(s.size());
  bytes(s.data(), s.size());
}

void ByteWriter::doubles(std::span<const double> v) {
  value<std::uint64_t>(v.size());
  bytes(v.data(), v.size() * sizeof(double));
}

void ByteReader::corrupt(const std::string& what) const {
  throw InputError(fmt::format("{}: {}; not a sound checkpoint", m_file.string(), what));
}

void ByteReader::bytes(void* p, std::size_t n) {
  if (n > m_bytes.size() - m_pos) corrupt("truncated");
  if (n) std::memcpy(p, m_bytes.data() + m_pos, n);
  m_pos += n;
}

std::uint64_t ByteReader::count(std::uint64_t max, const char* what) {
  const auto n = value<std::uint64_t>();
  if (n > max) corrupt(fmt::format("{} {} is out of range (at most {})", what, n, max));
  return n;
}

std::string ByteReader::text() {
  const std::uint64_t n = count(m_bytes.size() - m_pos, "a text length");
  std::string s(n, '\0');
  bytes(s.data(), n);
  return s;
}

std::vector<double> ByteReader::doubles() {
  const std::uint64_t n = count((m_bytes.size() - m_pos) / sizeof(double), "an array length");
  std::vector<double> v(n);
  bytes(v.data(), n * sizeof(double));
  return v;
}

void ByteReader::skip_doubles() {
  const std::uint64_t n = count((m_bytes.size() - m_pos) / sizeof(double), "an array length");
  m_pos += n * sizeof(double);
}

void write_meta(ByteWriter& w, const CheckpointMeta& m) {
  w.value<std::int64_t>(m.step);
  w.value<double>(m.time);
  w.text(m.stop_reason);
  w.value<std::uint64_t>(m.fingerprint);
  w.value<std::uint64_t>(m.deck.size());
  for (const DeckEntry& e : m.deck) {
    w.text(e.key);
    w.text(e.value);
    w.value<std::uint8_t>(static_cast<std::uint8_t>(e.role));
    w.value<std::int64_t>(e.from_step);
  }
}

CheckpointMeta read_meta(ByteReader& r) {
  CheckpointMeta m;
  m.step = r.value<std::int64_t>();
  // Counters are range-checked even under a good checksum: 10^15 steps is beyond any run.
  if (m.step < 0 || m.step > max_checkpoint_step)
    r.corrupt(fmt::format("its step counter {} is out of range", m.step));
  m.time = r.value<double>();
  if (!std::isfinite(m.time)) r.corrupt(fmt::format("its time {} is not finite", m.time));
  m.stop_reason = r.text();
  m.fingerprint = r.value<std::uint64_t>();
  const std::uint64_t n = r.count(max_entries, "the number of deck entries");
  for (std::uint64_t i = 0; i < n; ++i) {
    DeckEntry e;
    e.key = r.text();
    e.value = r.text();
    const auto role = r.value<std::uint8_t>();
    if (role > static_cast<std::uint8_t>(EntryRole::schedule)) r.corrupt("a deck entry has an unknown role");
    e.role = static_cast<EntryRole>(role);
    e.from_step = r.value<std::int64_t>();
    m.deck.push_back(std::move(e));
  }
  return m;
}

void write_checkpoint_file(const std::filesystem::path& file, CheckpointKind kind, std::uint32_t version,
                           std::string_view payload) {
  const std::filesystem::path tmp = temporary_of(file);
  {
    ByteWriter head;
    head.bytes(magic, sizeof magic);
    head.value<std::uint32_t>(static_cast<std::uint32_t>(kind));
    head.value<std::uint32_t>(version);
    head.value<std::uint64_t>(payload.size());
    Fnv1a64 sum;
    sum.add(head.buffer());
    sum.add(payload);
    const std::uint64_t checksum = sum.value();
    OutputFile out(tmp);
    try {
      out.write(head.buffer());
      out.write(payload);
      out.write(&checksum, sizeof checksum);
      out.sync();
      out.close();
    } catch (...) {
      // A bad write never replaces a good checkpoint: the torn temporary goes, `file` stays.
      out = OutputFile();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw;
    }
  }
  replace_keeping_previous(tmp, file);
}

namespace {

// Reads and checks one file; returns an empty string (and sets `why`) when it is not sound.
bool read_envelope(const std::filesystem::path& file, CheckpointKind kind, std::uint32_t max_version,
                   OpenedCheckpoint& out, std::string& why, bool& wrong_kind) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    why = std::filesystem::exists(file, ec) ? "is not a file" : "no such checkpoint";
    return false;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    why = "cannot be read";
    return false;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < envelope_bytes || std::memcmp(bytes.data(), magic, sizeof magic) != 0) {
    if (bytes.rfind("FFFLOW01", 0) == 0 ||
        bytes.find("freeflight trajectory checkpoint v1") != std::string::npos)
      why =
          "was written by an older freeflight (checkpoint format 1, without a checksum); run the case "
          "from its start";
    else
      why = bytes.size() < envelope_bytes && bytes.size() >= 8 && std::memcmp(bytes.data(), magic, 8) == 0
                ? "is truncated"
                : "is not a freeflight checkpoint";
    return false;
  }
  std::uint32_t k = 0, version = 0;
  std::uint64_t size = 0, checksum = 0;
  std::memcpy(&k, bytes.data() + 8, 4);
  std::memcpy(&version, bytes.data() + 12, 4);
  std::memcpy(&size, bytes.data() + 16, 8);
  if (size != bytes.size() - envelope_bytes) {
    why = fmt::format("is damaged (it holds {} bytes, its header says {})", bytes.size(),
                      size + envelope_bytes);
    return false;
  }
  std::memcpy(&checksum, bytes.data() + bytes.size() - 8, 8);
  if (fnv1a64(std::string_view(bytes).substr(0, bytes.size() - 8)) != checksum) {
    why = "is damaged (its checksum does not match its contents: a flipped bit or a torn copy)";
    return false;
  }
  if (k != static_cast<std::uint32_t>(kind)) {
    wrong_kind = true;
    why = fmt::format("is a {} checkpoint, this case is a {} case",
                      k == static_cast<std::uint32_t>(CheckpointKind::flow)         ? "flow"
                      : k == static_cast<std::uint32_t>(CheckpointKind::trajectory) ? "trajectory"
                                                                                    : "foreign",
                      to_string(kind));
    return false;
  }
  if (version == 0 || version > max_version) {
    why = fmt::format("has checkpoint format {}; this freeflight reads up to {}", version, max_version);
    return false;
  }
  out.file = file;
  out.version = version;
  out.payload = bytes.substr(envelope_head, size);
  return true;
}

}  // namespace

OpenedCheckpoint open_checkpoint(const std::filesystem::path& file, CheckpointKind kind,
                                 std::uint32_t max_version) {
  OpenedCheckpoint c;
  std::string why;
  bool wrong_kind = false;
  if (read_envelope(file, kind, max_version, c, why, wrong_kind)) return c;
  const std::filesystem::path prev = previous_of(file);
  std::string why_prev;
  bool prev_wrong_kind = false;
  // A checkpoint of another kind is the user's mistake, not damage: no fallback hides it.
  if (!wrong_kind && std::filesystem::exists(prev) &&
      read_envelope(prev, kind, max_version, c, why_prev, prev_wrong_kind)) {
    log::warn("warning: {} {}; continuing from the previous checkpoint {}", file.string(), why,
              prev.string());
    return c;
  }
  throw InputError(fmt::format("{}: {}", file.string(), why));
}

}  // namespace freeflight::coupling
