#pragma once
// The whole case deck, parsed and validated. `load_case` reads the deck (and its includes), checks every
// key, and returns typed structs for the run; any error throws InputError naming file:line:col and key.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/enum_names.hpp"

namespace freeflight::coupling {
struct FlowConfig;
struct TrajectoryConfig;
struct FreeFlightConfig;
}  // namespace freeflight::coupling

namespace freeflight::deck {

enum class CaseType { flow, trajectory, free_flight };
inline constexpr EnumName<CaseType> case_type_names[] = {
    {CaseType::flow, "flow"}, {CaseType::trajectory, "trajectory"}, {CaseType::free_flight, "free_flight"}};
constexpr std::span<const EnumName<CaseType>> enum_names(CaseType) { return case_type_names; }

struct Case {
  std::filesystem::path deck_file;
  // The deck, its includes, and the grid and table files it names.
  std::vector<std::filesystem::path> input_files;
  std::string name;
  std::string description;
  CaseType type = CaseType::flow;
  // Set when type == flow, and when type == free_flight: then the free flight's flow part (free_flight->flow,
  // which the grid commands and checks use as any flow case's).
  std::shared_ptr<const coupling::FlowConfig> flow;
  std::shared_ptr<const coupling::TrajectoryConfig> trajectory;   // set when type == trajectory
  std::shared_ptr<const coupling::FreeFlightConfig> free_flight;  // set when type == free_flight
};

Case load_case(const std::filesystem::path& file);
// A few lines saying what the case will do, printed by `freeflight check` and at the start of a run.
std::string summarize(const Case& c);

}  // namespace freeflight::deck
