#pragma once
// SIGINT (Ctrl-C) and SIGTERM (a batch queue at its wall-time limit) ask the run to stop after its
// current step with a checkpoint (core/stop_request.hpp). The handler only records the signal; a second
// one while the first is pending ends the process at once (the checkpoints are atomic, so that is safe).

namespace freeflight::app {

// Installs the handlers for the rest of the process: a signal that comes after the run's last step, while
// the process closes its files and MPI, is recorded and changes nothing (the run is complete and exits
// with its own code); with the default action back it would kill the finished run by the signal.
void stop_on_signals();

// The exit code for a run stopped by `signal`: 128 + signal (130 for SIGINT, 143 for SIGTERM).
int exit_code_for_signal(int signal);

}  // namespace freeflight::app
