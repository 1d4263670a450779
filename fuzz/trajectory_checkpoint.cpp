// Fuzz target: the trajectory checkpoint reader (coupling/trajectory_checkpoint.hpp) on one file of any
// bytes.

#include "coupling/trajectory_checkpoint.hpp"
#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "scratch_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freeflight;
  fuzz::ScratchDir& dir = fuzz::ScratchDir::instance();
  const auto file = dir.write("checkpoint.bin", {data, size});
  try {
    (void)coupling::read_trajectory_checkpoint(file);
  } catch (const InputError&) {
  }
  return 0;
}
