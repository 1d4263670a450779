#pragma once
// A request to stop a run at the end of its current step (SIGINT, SIGTERM). The app's signal handler
// (app/signal_handling.hpp) sets it, which is all a handler may safely do; the time loops read it once
// per step, agree on it over the ranks, write a checkpoint and return.

namespace freeflight {

// The signal number that asked to stop, 0 when none.
int stop_requested();
// Async-signal-safe: stores `signal` unless a request is already pending. Returns the signal pending
// before this call (0 when none).
int request_stop(int signal);
void clear_stop_request();

}  // namespace freeflight
