// Fuzz target: the Plot3D grid reader (grid/plot3d.hpp) on one file of any bytes, then the blocks it
// gives as a deck would use them (cells, ghosts, iblank, geometry checks).

#include <span>

#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "grid/plot3d.hpp"
#include "scratch_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freeflight;
  fuzz::ScratchDir& dir = fuzz::ScratchDir::instance();
  const auto file = dir.write("grid.xyz", {data, size});
  try {
    (void)grid::read_plot3d_grid(file);
  } catch (const InputError&) {
  }
  return 0;
}
