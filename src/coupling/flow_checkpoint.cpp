#include "coupling/flow_checkpoint.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <span>
#include <string>

#include "core/error.hpp"
#include "parallel/block_gather.hpp"
#include "parallel/collective_error.hpp"

namespace freeflight::coupling {

namespace {

constexpr char magic[8] = {'F', 'F', 'F', 'L', 'O', 'W', '0', '1'};

class Writer {
 public:
  explicit Writer(const std::filesystem::path& p) : m_f(std::fopen(p.c_str(), "wb")), m_path(p) {
    if (!m_f) throw RunError("cannot write checkpoint " + p.string());
  }
  ~Writer() {
    if (m_f) std::fclose(m_f);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  void bytes(const void* p, std::size_t n) {
    if (n && std::fwrite(p, 1, n, m_f) != n) throw RunError("cannot write checkpoint " + m_path.string());
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof(T));
  }
  void doubles(std::span<const double> v) {
    value<std::uint64_t>(v.size());
    bytes(v.data(), v.size() * sizeof(double));
  }
  void close() {
    if (std::fclose(m_f) != 0) throw RunError("cannot write checkpoint " + m_path.string());
    m_f = nullptr;
  }

 private:
  std::FILE* m_f;
  std::filesystem::path m_path;
};

class Reader {
 public:
  explicit Reader(const std::filesystem::path& p) : m_f(std::fopen(p.c_str(), "rb")), m_path(p) {
    if (!m_f) throw InputError("cannot read checkpoint " + p.string());
    if (std::fseek(m_f, 0, SEEK_END) != 0 || (m_size = std::ftell(m_f)) < 0 ||
        std::fseek(m_f, 0, SEEK_SET) != 0)
      throw InputError("cannot read checkpoint " + p.string());
  }
  ~Reader() {
    if (m_f) std::fclose(m_f);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  void bytes(void* p, std::size_t n) {
    if (n && std::fread(p, 1, n, m_f) != n)
      throw InputError("checkpoint " + m_path.string() + " is truncated");
  }
  template <class T>
  T value() {
    T v{};
    bytes(&v, sizeof(T));
    return v;
  }
  // Bytes from the read position to the end: a count read from the file is checked against it before
  // anything is allocated for it, so a corrupt count is refused, never allocated.
  std::uint64_t left() const {
    const long at = std::ftell(m_f);
    return at < 0 || at > m_size ? 0 : std::uint64_t(m_size - at);
  }
  // A count of items of `item_bytes` each that must all lie in the rest of the file.
  std::uint64_t count(std::uint64_t item_bytes) {
    const auto n = value<std::uint64_t>();
    if (n > left() / item_bytes)
      throw InputError("checkpoint " + m_path.string() + " is corrupt: a count of " + std::to_string(n) +
                       " items needs more bytes than the file has left");
    return n;
  }
  std::vector<double> doubles() {
    const auto n = count(sizeof(double));
    std::vector<double> v(n);
    bytes(v.data(), n * sizeof(double));
    return v;
  }
  void skip_doubles() {
    const auto n = count(sizeof(double));
    if (std::fseek(m_f, long(n * sizeof(double)), SEEK_CUR) != 0)
      throw InputError("checkpoint " + m_path.string() + " is corrupt");
  }

 private:
  std::FILE* m_f;
  std::filesystem::path m_path;
  long m_size = 0;
};

void write_header(Writer& w, const FlowRunState& run, std::size_t blocks) {
  w.bytes(magic, sizeof magic);
  w.value<std::int64_t>(run.state.steps_done);
  w.value<double>(run.state.time);
  w.value<std::int32_t>(run.state.have_previous ? 1 : 0);
  for (double v : run.first_l2) w.value<double>(v);
  w.value<std::uint64_t>(run.history.size());
  for (const ResidualRow& r : run.history) {
    w.value<std::int64_t>(r.step);
    w.value<double>(r.time);
    for (double v : r.l2) w.value<double>(v);
  }
  w.value<std::uint64_t>(blocks);
}

void commit(Writer& w, const std::filesystem::path& tmp, const std::filesystem::path& file) {
  w.close();
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw RunError("cannot write checkpoint " + file.string() + ": " + ec.message());
}

std::filesystem::path temporary(const std::filesystem::path& file) { return file.string() + ".tmp"; }

}  // namespace

void write_flow_checkpoint(const std::filesystem::path& file, const FlowCheckpoint& cp) {
  Writer w(temporary(file));
  write_header(w, cp.run, cp.q.size());
  for (std::size_t b = 0; b < cp.q.size(); ++b) {
    w.doubles(cp.q[b]);
    w.doubles(cp.q_prev[b]);
  }
  commit(w, temporary(file), file);
}

void write_flow_checkpoint(const std::filesystem::path& file, const FlowRunState& run,
                           const parallel::BlockDistribution& d,
                           const std::function<std::vector<double>(std::size_t)>& levels) {
  std::optional<Writer> w;
  std::exception_ptr open_error;
  if (d.rank == 0) {
    try {
      w.emplace(temporary(file));
      write_header(*w, run, d.blocks());
    } catch (...) {
      open_error = std::current_exception();
      w.reset();
    }
  }
  parallel::gather_blocks_to_root(d, levels, [&](std::size_t, std::span<const double> both) {
    if (!w) return;
    const std::size_t half = both.size() / 2;
    w->doubles(both.first(half));
    w->doubles(both.subspan(half));
  });
  parallel::collectively([&] {
    if (open_error) std::rethrow_exception(open_error);
    if (w) commit(*w, temporary(file), file);
  });
}

FlowCheckpoint read_flow_checkpoint(const std::filesystem::path& file,
                                    const std::function<bool(std::size_t)>& wanted) {
  Reader r(file);
  char m[8];
  r.bytes(m, sizeof m);
  if (std::memcmp(m, magic, sizeof m) != 0)
    throw InputError(file.string() + " is not a freeflight flow checkpoint");
  FlowCheckpoint cp;
  cp.run.state.steps_done = r.value<std::int64_t>();
  cp.run.state.time = r.value<double>();
  cp.run.state.have_previous = r.value<std::int32_t>() != 0;
  for (double& v : cp.run.first_l2) v = r.value<double>();
  const auto nh = r.count(sizeof(std::int64_t) + 6 * sizeof(double));  // step, time, 5 residuals
  for (std::uint64_t h = 0; h < nh; ++h) {
    ResidualRow row;
    row.step = r.value<std::int64_t>();
    row.time = r.value<double>();
    for (double& v : row.l2) v = r.value<double>();
    cp.run.history.push_back(row);
  }
  const auto nb = r.count(2 * sizeof(std::uint64_t));  // each block: two level sizes at least
  cp.q.resize(nb);
  cp.q_prev.resize(nb);
  for (std::uint64_t b = 0; b < nb; ++b) {
    if (!wanted || wanted(b)) {
      cp.q[b] = r.doubles();
      cp.q_prev[b] = r.doubles();
    } else {
      r.skip_doubles();
      r.skip_doubles();
    }
  }
  return cp;
}

}  // namespace freeflight::coupling
