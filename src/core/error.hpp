#pragma once
// The two kinds of failure a user sees (exit codes in DESIGN.md / README):
//  - InputError: the deck, a grid file or an option is wrong; nothing has been written; exit 2.
//  - RunError: a run went wrong (NaN, failed assembly); a checkpoint of the last good step is kept; exit 3.

#include <stdexcept>
#include <string>

namespace freeflight {

enum class ExitCode : int { success = 0, failure = 1, bad_input = 2, run_failed = 3 };

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file could not be written or closed (a full disk, a lost mount): a RunError whose message names the
// file and the system's reason (core/output_file.hpp); the run adds which checkpoint is still good.
class WriteError : public RunError {
 public:
  using RunError::RunError;
};

}  // namespace freeflight
