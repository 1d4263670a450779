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
// Broadcast from rank 0.
void broadcast(std::span<double> values);
void broadcast(std::vector<char>& bytes);

}  // namespace freeflight::parallel
