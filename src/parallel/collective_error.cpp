#include "parallel/collective_error.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::parallel {

namespace {

enum class Kind : char { input = 'I', run = 'R', other = 'O' };

std::vector<char> describe(const std::exception_ptr& e) {
  Kind kind = Kind::other;
  std::string what = "unknown error";
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    kind = Kind::input;
    what = x.what();
  } catch (const RunError& x) {
    kind = Kind::run;
    what = x.what();
  } catch (const std::exception& x) {
    what = x.what();
  } catch (...) {
  }
  std::vector<char> bytes{static_cast<char>(kind)};
  bytes.insert(bytes.end(), what.begin(), what.end());
  return bytes;
}

}  // namespace

void rethrow_first_error(std::exception_ptr local) {
  if (size() == 1) {
    if (local) std::rethrow_exception(local);
    return;
  }
  const double first = min(local ? double(rank()) : double(size()));
  if (first >= double(size())) return;
  const int root = static_cast<int>(first);
  if (root == rank()) {
    std::vector<char> bytes = describe(local);
    broadcast(bytes, root);
    std::rethrow_exception(local);  // the original, with its exact type
  }
  std::vector<char> bytes;
  broadcast(bytes, root);
  const std::string what(bytes.begin() + 1, bytes.end());
  switch (static_cast<Kind>(bytes.front())) {
    case Kind::input:
      throw InputError(what);
    case Kind::run:
      throw RunError(what);
    case Kind::other:
      break;
  }
  throw std::runtime_error(what);
}

}  // namespace freeflight::parallel
