#pragma once
// OpenMP threads per rank for a run. One unless the user asks (`freeflight run --threads N`, or
// OMP_NUM_THREADS): the default sweep (lexicographic) runs on one thread, and on the shared 2-core
// development machine a second thread gains little even with the parallel orderings (flow/smoother.hpp,
// README "Threads and ranks").

namespace freeflight::flow {

// libgomp reads OMP_WAIT_POLICY once, before main; unset, its threads spin for a while before they sleep
// whenever they wait (at every loop's end, at the smoothers' waits), which on a loaded machine takes
// the cores the working threads need: at a load average of 9 on 2 cores a Newton sub-iteration took
// 4.5 us per cell on 2 spinning threads, 3.2 on 2 passive ones and 3.0 on one thread (bench_flow). So a
// program that may run threads calls this first: where OMP_WAIT_POLICY is unset it sets it to passive
// and executes itself again (same process, arguments and environment otherwise); it returns where the
// variable was set (the user's choice stands) or the exec failed (the run goes on as before).
void restart_with_passive_waiting(char** argv);

// OMP_NUM_THREADS when it holds one positive count, else 1.
int default_thread_count();

// The threads of this process's later OpenMP loops.
void use_threads(int count);

// The threads an OpenMP loop gets now.
int thread_count();

}  // namespace freeflight::flow
