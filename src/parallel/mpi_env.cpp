#include "parallel/mpi_env.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "core/log.hpp"

namespace freeflight::parallel {

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  log::settings().rank = rank();
}

MpiSession::~MpiSession() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

bool initialized() {
  int flag = 0;
  MPI_Initialized(&flag);
  int finalized = 0;
  MPI_Finalized(&finalized);
  return flag && !finalized;
}

int rank() {
  if (!initialized()) return 0;
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  if (!initialized()) return 1;
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

bool is_root() { return rank() == 0; }

void barrier() {
  if (initialized()) MPI_Barrier(MPI_COMM_WORLD);
}

void abort(int exit_code) {
  if (initialized()) MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::exit(exit_code);
}

void sum(std::span<double> values) {
  if (!initialized() || size() == 1) return;
  const int n = static_cast<int>(values.size());
  const int p = size();
  std::vector<double> all(is_root() ? static_cast<std::size_t>(n) * p : 0);
  MPI_Gather(values.data(), n, MPI_DOUBLE, all.data(), n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  if (is_root()) {
    for (int i = 0; i < n; ++i) {
      double s = 0.0;
      for (int r = 0; r < p; ++r) s += all[static_cast<std::size_t>(r) * n + i];
      values[i] = s;
    }
  }
  MPI_Bcast(values.data(), n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

double sum(double local) {
  sum(std::span<double>(&local, 1));
  return local;
}

double max(double local) {
  if (!initialized()) return local;
  double g = local;
  MPI_Allreduce(&local, &g, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);  // exact: max has no rounding
  return g;
}

double min(double local) {
  if (!initialized()) return local;
  double g = local;
  MPI_Allreduce(&local, &g, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return g;
}

bool any(bool local) {
  if (!initialized()) return local;
  int l = local ? 1 : 0, g = 0;
  MPI_Allreduce(&l, &g, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return g != 0;
}

void min(std::span<double> values) {
  if (!initialized() || size() == 1 || values.empty()) return;
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MIN,
                MPI_COMM_WORLD);
}

void merge_disjoint(std::span<double> values) {
  if (!initialized() || size() == 1 || values.empty()) return;
  // A bitwise OR of the 64-bit patterns: every other rank contributes all-zero bits, so the owner's
  // bits arrive unchanged (even -0.0 and NaN payloads, which a sum would not keep).
  static_assert(sizeof(double) == sizeof(std::uint64_t));
  std::vector<std::uint64_t> bits(values.size());
  std::memcpy(bits.data(), values.data(), values.size() * sizeof(double));
  MPI_Allreduce(MPI_IN_PLACE, bits.data(), static_cast<int>(bits.size()), MPI_UINT64_T, MPI_BOR,
                MPI_COMM_WORLD);
  std::memcpy(values.data(), bits.data(), values.size() * sizeof(double));
}

namespace {

// MPI counts are int: larger arrays go in pieces of this many elements.
constexpr std::size_t chunk = std::size_t(1) << 28;

}  // namespace

void broadcast(std::span<double> values, int root) {
  if (!initialized()) return;
  for (std::size_t o = 0; o < values.size(); o += chunk)
    MPI_Bcast(values.data() + o, static_cast<int>(std::min(chunk, values.size() - o)), MPI_DOUBLE, root,
              MPI_COMM_WORLD);
}

void broadcast(std::vector<char>& bytes, int root) {
  if (!initialized()) return;
  unsigned long long n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD);
  bytes.resize(n);
  for (std::size_t o = 0; o < n; o += chunk)
    MPI_Bcast(bytes.data() + o, static_cast<int>(std::min<std::size_t>(chunk, n - o)), MPI_CHAR, root,
              MPI_COMM_WORLD);
}

void send(std::span<const double> values, int to, int tag) {
  for (std::size_t o = 0; o < values.size(); o += chunk)
    MPI_Send(values.data() + o, static_cast<int>(std::min(chunk, values.size() - o)), MPI_DOUBLE, to, tag,
             MPI_COMM_WORLD);
}

void receive(std::span<double> values, int from, int tag) {
  for (std::size_t o = 0; o < values.size(); o += chunk)
    MPI_Recv(values.data() + o, static_cast<int>(std::min(chunk, values.size() - o)), MPI_DOUBLE, from, tag,
             MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

}  // namespace freeflight::parallel
