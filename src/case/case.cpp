#include "case/case.hpp"

#include <fmt/format.h>

#include "case/deck_table.hpp"
#include "case/flow_deck.hpp"
#include "case/free_flight_deck.hpp"
#include "case/trajectory_deck.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/free_flight.hpp"
#include "coupling/trajectory_run.hpp"

namespace freeflight::deck {

Case load_case(const std::filesystem::path& file) {
  std::error_code ec;  // (a name too long for the file system threw std::filesystem::filesystem_error)
  if (!std::filesystem::exists(file, ec))
    throw InputError(ec ? fmt::format("{}: cannot read the case deck: {}", file.string(), ec.message())
                        : fmt::format("{}: no such case deck", file.string()));
  if (std::filesystem::is_directory(file, ec))
    throw InputError(fmt::format("{}: is a directory, expected a case deck (.toml)", file.string()));
  const std::unique_ptr<Deck> deck = Deck::load(file);
  const Table root = deck->root();
  root.string_or("include", "");  // handled while loading; known here so it is not reported as unknown

  Case c;
  c.deck_file = file;
  const Table info = root.table("case");
  c.name = info.string_or("name", file.stem().string());
  c.description = info.string_or("description", "");
  c.type = info.choice<CaseType>("type");
  info.reject_unknown();
  switch (c.type) {
    case CaseType::flow:
      c.flow = std::make_shared<const coupling::FlowConfig>(parse_flow_case(root));
      break;
    case CaseType::trajectory:
      c.trajectory = std::make_shared<const coupling::TrajectoryConfig>(parse_trajectory_case(root));
      break;
    case CaseType::free_flight:
      c.free_flight = std::make_shared<const coupling::FreeFlightConfig>(parse_free_flight_case(root));
      c.flow = std::shared_ptr<const coupling::FlowConfig>(c.free_flight, &c.free_flight->flow);
      break;
  }
  deck->finish();
  c.input_files = deck->files();
  return c;
}

std::string summarize(const Case& c) {
  std::string s = fmt::format("case \"{}\" ({})", c.name, c.deck_file.string());
  if (!c.description.empty()) s += "\n  " + c.description;
  s += '\n';
  if (c.free_flight) {
    s += coupling::summarize(*c.free_flight);  // the flow part and the motion
  } else if (c.flow) {
    s += coupling::summarize(*c.flow);
  }
  if (c.trajectory) s += coupling::summarize(*c.trajectory);
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

}  // namespace freeflight::deck
