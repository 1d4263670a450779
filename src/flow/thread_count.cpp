#include "flow/thread_count.hpp"

#include <omp.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace freeflight::flow {

void restart_with_passive_waiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("OMP_WAIT_POLICY");  // exec failed: this process's libgomp still spins, say so truthfully
}

int default_thread_count() {
  const char* env = std::getenv("OMP_NUM_THREADS");
  if (env == nullptr) return 1;
  try {
    std::size_t used = 0;
    const int n = std::stoi(env, &used);
    if (used == std::string(env).size() && n >= 1) return n;
  } catch (const std::exception&) {
  }
  return 1;  // a list ("2,1") or junk: leave OpenMP's nesting alone and stay on one thread
}

void use_threads(int count) { omp_set_num_threads(count); }

int thread_count() { return omp_get_max_threads(); }

}  // namespace freeflight::flow
