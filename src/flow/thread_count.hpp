#pragma once
// OpenMP threads per rank for a run. One unless the user asks (`freeflight run --threads N`, or
// OMP_NUM_THREADS): the sweeps run on one thread, so a second thread gains little, and on a busy machine
// threads that spin while they wait (OpenMP's default wait policy, read before main) made runs 2 times
// slower than one thread; with OMP_WAIT_POLICY=passive two threads were 10-20 % faster than one.

namespace freeflight::flow {

// OMP_NUM_THREADS when it holds one positive count, else 1.
int default_thread_count();

// The threads of this process's later OpenMP loops.
void use_threads(int count);

// The threads an OpenMP loop gets now.
int thread_count();

}  // namespace freeflight::flow
