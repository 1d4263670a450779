#include "app/helper_script.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdlib>

#include "core/error.hpp"

namespace freeflight::app {

namespace {
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += (ch == '\'') ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}
}  // namespace

std::filesystem::path helper_script(const char* env_name, const char* built_in) {
  const char* env = std::getenv(env_name);
  const std::filesystem::path script = env ? std::filesystem::path(env) : std::filesystem::path(built_in);
  if (!std::filesystem::exists(script))
    throw RunError(fmt::format("script {} not found (set {})", script.string(), env_name));
  return script;
}

int run_helper_script(const std::filesystem::path& script, const std::vector<std::string>& args) {
  const char* python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string cmd = fmt::format("{} {}", python, shell_quote(script.string()));
  for (const std::string& a : args) {
    cmd += ' ';  // appended apart: `" " + std::string` trips GCC 12's false -Wrestrict warning
    cmd += shell_quote(a);
  }
  const int status = std::system(cmd.c_str());
  if (status == -1 || !WIFEXITED(status))
    throw RunError(fmt::format("could not run {}", script.filename().string()));
  return WEXITSTATUS(status);
}

std::set<std::filesystem::path> files_in(const std::filesystem::path& dir) {
  std::set<std::filesystem::path> files;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec))
    files.insert(it->path());
  return files;
}

}  // namespace freeflight::app
