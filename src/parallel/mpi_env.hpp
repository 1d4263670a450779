#pragma once
// MPI for the whole program: a serial run is one rank (DESIGN.md "Parallelism"). One MpiSession lives in
// main; everything else asks rank()/size() and uses the deterministic reductions below, so that 1 rank
// and N ranks give the same numbers to round-off.
//
// MPI starts only where it is needed: at once in a process an MPI launcher started (its ranks must meet),
// otherwise only when something asks for it (start_mpi: the parallel layer's own tests). MPI_Init takes
// 0.4-0.8 s (README "Start-up and memory"), most of what `--version`, a `check`, a trajectory run or a
// small flow run would cost. On a process that never started MPI everything below works as on one rank:
// rank 0 of 1, the reductions and broadcasts return their input, and a halo exchange has no peers (only
// messages to other ranks call MPI), so a serial flow or free-flight run never needs it.

#include <functional>
#include <span>
#include <vector>

namespace freeflight::parallel {

class MpiSession {
 public:
  // Starts MPI at once when a launcher started this process (started_by_launcher), else leaves it to
  // start_mpi.
  MpiSession(int& argc, char**& argv);
  ~MpiSession();  // MPI_Finalize, where MPI was started
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

// MPI_Init_thread (funneled: OpenMP threads never call MPI) where MPI is not running yet; the log learns
// this process's rank. For work that must call MPI even on one rank (tests of the MPI paths).
void start_mpi();

// Whether an MPI launcher (mpirun, mpiexec, srun, ...) started this process, from the environment it had
// at start-up (read once, before MPI_Init adds variables of its own; see launcher_environment).
bool started_by_launcher();
// The same decision for any environment (`getenv` returns a variable's value or null; for tests). True
// where a variable set by a launcher for its processes is present: OpenMPI's mpirun (OMPI_COMM_WORLD_SIZE),
// a PMIx server such as OpenMPI 5's or srun --mpi=pmix (PMIX_RANK), MPICH's, Intel MPI's and Flux's Hydra
// or PMI-1/2 (PMI_RANK, PMI_SIZE, PMI_FD, MPI_LOCALNRANKS), MVAPICH's mpirun_rsh (MV2_COMM_WORLD_RANK),
// Cray's PALS and ALPS (PALS_RANKID, ALPS_APP_PE), or a Slurm job step (SLURM_STEP_ID holding a step
// number: Slurm's batch shell and salloc set SLURM_JOB_ID and the like but no numbered step, the test
// OpenMPI's own Slurm detection makes).
bool launcher_environment(const std::function<const char*(const char*)>& getenv);

bool initialized();
int rank();
int size();
bool is_root();
void barrier();
// Ends every rank at once, for failures seen by only some of them.
[[noreturn]] void abort(int exit_code);

// Sum over ranks in rank order, the same on every rank: each rank's partial sums are gathered to rank 0,
// added in a fixed order and broadcast, so the result never depends on message timing.
double sum(double local);
void sum(std::span<double> values);
double max(double local);
double min(double local);
bool any(bool local);
// Element-wise minimum over ranks, the same on every rank (exact: no rounding).
void min(std::span<double> values);
// Every rank ends with every entry, bit for bit, when each entry is set on exactly one rank and is +0.0
// on all the others. For small per-block tables (residual sums, probe samples), not for fields.
void merge_disjoint(std::span<double> values);
// Broadcast from `root`.
void broadcast(std::span<double> values, int root = 0);
void broadcast(std::vector<char>& bytes, int root = 0);
// Blocking point-to-point transfer of a known number of doubles (block data to rank 0 for output;
// later halo exchange). Messages between two ranks with the same tag arrive in the order sent.
void send(std::span<const double> values, int to, int tag);
void receive(std::span<double> values, int from, int tag);

}  // namespace freeflight::parallel
