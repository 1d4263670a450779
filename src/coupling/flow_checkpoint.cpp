#include "coupling/flow_checkpoint.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"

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
  void doubles(const std::vector<double>& v) {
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
  std::vector<double> doubles() {
    const auto n = value<std::uint64_t>();
    if (n > (std::uint64_t(1) << 36)) throw InputError("checkpoint " + m_path.string() + " is corrupt");
    std::vector<double> v(n);
    bytes(v.data(), n * sizeof(double));
    return v;
  }

 private:
  std::FILE* m_f;
  std::filesystem::path m_path;
};

}  // namespace

void write_flow_checkpoint(const std::filesystem::path& file, const FlowCheckpoint& cp) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    Writer w(tmp);
    w.bytes(magic, sizeof magic);
    w.value<std::int64_t>(cp.state.steps_done);
    w.value<double>(cp.state.time);
    w.value<std::int32_t>(cp.state.have_previous ? 1 : 0);
    for (double v : cp.first_l2) w.value<double>(v);
    w.value<std::uint64_t>(cp.history.size());
    for (const ResidualRow& r : cp.history) {
      w.value<std::int64_t>(r.step);
      w.value<double>(r.time);
      for (double v : r.l2) w.value<double>(v);
    }
    w.value<std::uint64_t>(cp.q.size());
    for (std::size_t b = 0; b < cp.q.size(); ++b) {
      w.doubles(cp.q[b]);
      w.doubles(cp.q_prev[b]);
    }
    w.close();
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw RunError("cannot write checkpoint " + file.string() + ": " + ec.message());
}

FlowCheckpoint read_flow_checkpoint(const std::filesystem::path& file) {
  Reader r(file);
  char m[8];
  r.bytes(m, sizeof m);
  if (std::memcmp(m, magic, sizeof m) != 0)
    throw InputError(file.string() + " is not a freeflight flow checkpoint");
  FlowCheckpoint cp;
  cp.state.steps_done = r.value<std::int64_t>();
  cp.state.time = r.value<double>();
  cp.state.have_previous = r.value<std::int32_t>() != 0;
  for (double& v : cp.first_l2) v = r.value<double>();
  const auto nh = r.value<std::uint64_t>();
  if (nh > (std::uint64_t(1) << 32)) throw InputError("checkpoint " + file.string() + " is corrupt");
  for (std::uint64_t h = 0; h < nh; ++h) {
    ResidualRow row;
    row.step = r.value<std::int64_t>();
    row.time = r.value<double>();
    for (double& v : row.l2) v = r.value<double>();
    cp.history.push_back(row);
  }
  const auto nb = r.value<std::uint64_t>();
  if (nb > 100000) throw InputError("checkpoint " + file.string() + " is corrupt");
  for (std::uint64_t b = 0; b < nb; ++b) {
    cp.q.push_back(r.doubles());
    cp.q_prev.push_back(r.doubles());
  }
  return cp;
}

}  // namespace freeflight::coupling
