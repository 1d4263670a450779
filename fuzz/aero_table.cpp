// Fuzz target: the aero table reader (case/aero_table_csv.hpp). The input is a coefficient file,
// optionally followed by "%%file damping.csv" and a damping file (fuzz/scratch_dir.hpp); a table that
// is read is then interpolated at its corners and beyond, as a trajectory would.

#include <cmath>
#include <limits>

#include "case/aero_table_csv.hpp"
#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "scratch_dir.hpp"

namespace {

void interpolate_everywhere(const freeflight::motion::AeroTable& t) {
  using freeflight::motion::interpolate;
  using freeflight::motion::interpolate_damping;
  const double inf = std::numeric_limits<double>::infinity();
  for (double m :
       {-1.0, 0.0, t.mach.front(), 0.5 * (t.mach.front() + t.mach.back()), t.mach.back(), 1e300, inf})
    for (double a : {-1.0, 0.0, t.alpha_total.front(), t.alpha_total.back(), 4.0, inf}) {
      (void)interpolate(t, m, a);
      (void)interpolate_damping(t, m);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freeflight;
  const fuzz::Bundle bundle = fuzz::split_bundle({data, size});
  fuzz::ScratchDir& dir = fuzz::ScratchDir::instance();
  const auto coefficients = dir.write("aero.csv", bundle.main);
  const fuzz::FilePart* damping = nullptr;
  for (const fuzz::FilePart& p : bundle.files)
    if (p.name == "damping.csv") damping = &p;
  try {
    const motion::AeroTable t =
        damping ? deck::read_aero_table(coefficients, dir.write("damping.csv", damping->bytes))
                : deck::read_aero_table(coefficients);
    interpolate_everywhere(t);
  } catch (const InputError&) {
  }
  dir.clear();
  return 0;
}
