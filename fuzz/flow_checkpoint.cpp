// Fuzz target: the flow checkpoint reader (coupling/flow_checkpoint.hpp) on one file of any bytes, read
// whole and as a rank that owns only the even blocks would read it.

#include "coupling/flow_checkpoint.hpp"
#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "scratch_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freeflight;
  fuzz::ScratchDir& dir = fuzz::ScratchDir::instance();
  const auto file = dir.write("flow.checkpoint", {data, size});
  try {
    (void)coupling::read_flow_checkpoint(file);
  } catch (const InputError&) {
  }
  try {
    (void)coupling::read_flow_checkpoint(file, [](std::size_t b) { return b % 2 == 0; });
  } catch (const InputError&) {
  }
  return 0;
}
