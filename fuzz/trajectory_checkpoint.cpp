// Fuzz target: the trajectory checkpoint reader (coupling/trajectory_checkpoint.hpp) on one file of any
// bytes, also with its checksum made valid (checkpoint_checksum.hpp), so the payload parser is fuzzed too.

#include "coupling/trajectory_checkpoint.hpp"
#include "checkpoint_checksum.hpp"
#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "scratch_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freeflight;
  fuzz::ScratchDir& dir = fuzz::ScratchDir::instance();
  fuzz::as_is_and_with_valid_checksum({data, size}, [&](std::span<const std::uint8_t> bytes) {
    const auto file = dir.write("checkpoint.bin", bytes);
    try {
      (void)coupling::read_trajectory_checkpoint(file);
    } catch (const InputError&) {
    }
  });
  return 0;
}
