#pragma once
// How `freeflight plot` and `freeflight compare` run their Python scripts (scripts/freeflight_plot.py,
// scripts/freeflight_compare.py): Debian's /usr/bin/python3, which has numpy and matplotlib from
// python3-numpy and python3-matplotlib (a python3 earlier in PATH may not), and the script from the source
// tree unless an environment variable names another.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace freeflight::app {

// The script: the environment variable `env_name` when set, else `built_in` (a compile definition). Throws
// RunError when the file is not there, naming the variable that overrides it.
std::filesystem::path helper_script(const char* env_name, const char* built_in);

// Runs `python3 script args...` (every argument quoted for the shell) and returns its exit status. Throws
// RunError when it could not be started or did not exit normally.
int run_helper_script(const std::filesystem::path& script, const std::vector<std::string>& args);

// The entries of `dir` (none when it does not exist): what a script added is the difference after it ran.
std::set<std::filesystem::path> files_in(const std::filesystem::path& dir);

}  // namespace freeflight::app
