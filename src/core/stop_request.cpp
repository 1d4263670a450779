#include "core/stop_request.hpp"

#include <csignal>

namespace freeflight {

namespace {
volatile std::sig_atomic_t pending = 0;
}

int stop_requested() { return pending; }

int request_stop(int signal) {
  const int before = pending;
  if (before == 0) pending = signal;
  return before;
}

void clear_stop_request() { pending = 0; }

}  // namespace freeflight
