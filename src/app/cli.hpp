#pragma once

namespace freeflight::app {

// The whole freeflight program: parses the command line, dispatches the subcommand, maps failures to
// exit codes (0 success, 2 bad input, 3 run failed).
int main(int argc, char** argv);

}  // namespace freeflight::app
