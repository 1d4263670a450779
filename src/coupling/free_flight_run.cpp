#include "coupling/free_flight.hpp"

#include "core/error.hpp"

namespace freeflight::coupling {

// Placeholder until the coupled step lands (issue 11): the deck and CLI build against this.
FreeFlightResult run_free_flight(const FreeFlightConfig&, const RunContext&) {
  throw RunError("free flight: not built yet");
}

RestartCheck check_free_flight_restart(const FreeFlightConfig&, const std::filesystem::path&) {
  throw RunError("free flight: not built yet");
}

std::string summarize(const FreeFlightConfig& cfg) { return summarize(cfg.flow); }

std::filesystem::path motion_history_file(const std::filesystem::path& dir, const std::string& body_name) {
  return dir / ("motion_" + body_name + ".csv");
}

}  // namespace freeflight::coupling
