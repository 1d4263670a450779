#include "flow/thread_count.hpp"

#include <omp.h>

#include <cstdlib>
#include <string>

namespace freeflight::flow {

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
