#pragma once
// MPI for the whole program: a serial run is one rank (DESIGN.md "Parallelism"). One MpiSession lives in
// main; everything else asks rank()/size() and uses the deterministic reductions below, so that 1 rank
// and N ranks give the same numbers to round-off.

#include <span>
#include <vector>

namespace freeflight::parallel {

class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);  // MPI_Init_thread (funneled: OpenMP threads never call MPI)
  ~MpiSession();                        // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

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
