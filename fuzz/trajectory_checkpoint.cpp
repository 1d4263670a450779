// Fuzz target: the trajectory checkpoint reader (coupling/trajectory_checkpoint.hpp) on one file of any
// bytes, also with its checksum made valid (checkpoint_checksum.hpp), so the payload parser is fuzzed too.

#include "checkpoint_checksum.hpp"
#include "core/error.hpp"
#include "coupling/trajectory_checkpoint.hpp"
#include "fuzz_target.hpp"
#include "scratch_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freeflight;
  fuzz::ScratchDir& dir = fuzz::ScratchDir::instance();
  const std::string fixed = fuzz::with_valid_checksum({data, size});
  for (const std::span<const std::uint8_t> bytes :
       {std::span<const std::uint8_t>(data, size),
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(fixed.data()), fixed.size())}) {
    const auto file = dir.write("checkpoint.bin", bytes);
    try {
      (void)coupling::read_trajectory_checkpoint(file);
    } catch (const InputError&) {
    }
  }
  return 0;
}
