#include "app/signal_handling.hpp"

#include <unistd.h>

#include <csignal>

#include "core/stop_request.hpp"

namespace freeflight::app {

namespace {

extern "C" void on_stop_signal(int signal) {
  // Async-signal-safe only: a flag, or _exit on the second signal.
  if (request_stop(signal) != 0) ::_exit(exit_code_for_signal(signal));
}

}  // namespace

int exit_code_for_signal(int signal) { return 128 + signal; }

void stop_on_signals() {
  clear_stop_request();
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // writes in progress go on; the loop checks the flag after the step
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace freeflight::app
