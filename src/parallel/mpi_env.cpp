#include "parallel/mpi_env.hpp"

#include <mpi.h>

#include <cstdlib>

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

void broadcast(std::span<double> values) {
  if (initialized()) MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

void broadcast(std::vector<char>& bytes) {
  if (!initialized()) return;
  unsigned long long n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  bytes.resize(n);
  MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

}  // namespace freeflight::parallel
