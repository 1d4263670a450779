// Fuzz target: the case-deck parser, all that `freeflight check` does: TOML, includes, typed validation
// of flow and trajectory decks, the Plot3D grids and aero tables they name, and the summary. The input is
// the deck, optionally followed by files it names ("%%file NAME" parts, fuzz/scratch_dir.hpp), all
// written to the scratch folder as case.toml and NAME.

#include "case/case.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "fuzz_target.hpp"
#include "scratch_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freeflight;
  if (fuzz::names_system_paths({data, size})) return 0;
  log::settings().level = log::Level::quiet;
  const fuzz::Bundle bundle = fuzz::split_bundle({data, size});
  fuzz::ScratchDir& dir = fuzz::ScratchDir::instance();
  const auto deck = dir.write("case.toml", bundle.main);
  for (const fuzz::FilePart& p : bundle.files)
    if (p.name != "case.toml") dir.write(p.name, p.bytes);
  try {
    const deck::Case c = deck::load_case(deck);
    (void)deck::summarize(c);
  } catch (const InputError&) {
  }
  dir.clear();
  return 0;
}
