// Fuzz target: the flow checkpoint reader (coupling/flow_checkpoint.hpp) on one file of any bytes, read
// whole and as a rank that owns only the even blocks would read it; each input also with its checksum
// made valid (checkpoint_checksum.hpp), so the payload parser is fuzzed too.

#include "coupling/flow_checkpoint.hpp"
#include "checkpoint_checksum.hpp"
#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "scratch_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freeflight;
  fuzz::ScratchDir& dir = fuzz::ScratchDir::instance();
  fuzz::as_is_and_with_valid_checksum({data, size}, [&](std::span<const std::uint8_t> bytes) {
    const auto file = dir.write("flow.checkpoint", bytes);
    try {
      (void)coupling::read_flow_checkpoint(file);
    } catch (const InputError&) {
    }
    try {
      (void)coupling::read_flow_checkpoint(file, [](std::size_t b) { return b % 2 == 0; });
    } catch (const InputError&) {
    }
  });
  return 0;
}
