#include "parallel/mpi_env.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/log.hpp"

namespace freeflight::parallel {

namespace {

// Slurm numbers the steps of a job from 0; the ids from SLURM_MAX_NORMAL_STEP_ID (0xfffffff0) up name
// its batch script, extern and interactive steps, none of which is an MPI launch.
constexpr unsigned long long slurm_max_normal_step_id = 0xfffffff0ULL;

bool is_slurm_job_step(const char* step_id) {
  if (step_id == nullptr || *step_id == '\0') return false;
  const std::string s(step_id);
  if (s.find_first_not_of("0123456789") != std::string::npos || s.size() > 10) return false;
  return std::stoull(s) < slurm_max_normal_step_id;
}

void start_mpi(int* argc, char*** argv) {
  (void)started_by_launcher();  // read the environment before MPI_Init adds to it
  if (initialized()) return;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (finalized) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  log::settings().rank = rank();
}

}  // namespace

bool launcher_environment(const std::function<const char*(const char*)>& getenv) {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "PMI_FD",
                        "MPI_LOCALNRANKS", "MV2_COMM_WORLD_RANK", "PALS_RANKID", "ALPS_APP_PE"})
    if (getenv(v) != nullptr) return true;
  return is_slurm_job_step(getenv("SLURM_STEP_ID"));
}

bool started_by_launcher() {
  static const bool launched = launcher_environment([](const char* v) { return std::getenv(v); });
  return launched;
}

MpiSession::MpiSession(int& argc, char**& argv) {
  if (started_by_launcher()) start_mpi(&argc, &argv);
}

MpiSession::~MpiSession() {
  if (initialized()) MPI_Finalize();
}

void start_mpi() { start_mpi(nullptr, nullptr); }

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
