#pragma once
// Failures that only some ranks see (a file rank 0 cannot write, a bad cell in a block one rank owns) must
// stop every rank, with one message, instead of leaving the others waiting in a collective call. Each rank
// catches what it threw; one collective call then tells every rank whether any failed, and if so every
// rank throws the lowest failing rank's error: the same kind (InputError, RunError, else
// std::runtime_error) and the same message, which rank 0 alone prints (core/log.hpp).

#include <exception>
#include <utility>

namespace freeflight::parallel {

// Collective: call on every rank, with this rank's failure or nullptr. Returns only when no rank failed.
void rethrow_first_error(std::exception_ptr local);

// Collective: runs `f` on this rank, then agrees on the outcome as rethrow_first_error does.
template <class F>
void collectively(F&& f) {
  std::exception_ptr e;
  try {
    std::forward<F>(f)();
  } catch (...) {
    e = std::current_exception();
  }
  rethrow_first_error(e);
}

}  // namespace freeflight::parallel
