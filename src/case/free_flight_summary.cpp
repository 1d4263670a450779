#include "case/free_flight_summary.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"

namespace freeflight::deck {

namespace {

std::string vec(const Vec3& v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z); }

std::string flow_body_name(const coupling::FreeFlightConfig& cfg, int b) {
  return b >= 0 && b < int(cfg.flow.bodies.size()) ? cfg.flow.bodies[std::size_t(b)].name : "";
}

}  // namespace

std::string describe_free_flight(const coupling::FreeFlightConfig& cfg) {
  using constants::deg;
  const bool pinned = cfg.mode == coupling::FreeFlightMode::pinned;
  std::string s = fmt::format(
      "free flight: {} mode ({}), {:.6g} s of flight{}, motion updated {}{}\n", name_of(cfg.mode),
      pinned ? fmt::format("frame C follows body '{}'", flow_body_name(cfg, cfg.flow.frame.follow_body))
             : std::string("frame C at rest"),
      cfg.end_time, cfg.stop_at_ground ? " or the ground" : "",
      cfg.motion_update == coupling::MotionUpdate::per_step ? "once a step" : "every Newton sub-iteration",
      cfg.apply_loads ? "" : "; loads NOT applied (ballistic)");
  s += fmt::format("  atmosphere {} from {:.1f} m; gravity {}\n", name_of(cfg.atmosphere.model),
                   cfg.atmosphere.release_altitude,
                   cfg.gravity.model == motion::GravityModel::constant
                       ? fmt::format("constant {} m/s^2", cfg.gravity.g0)
                       : fmt::format("inverse_square, mu {:.6g} m^3/s^2, planet radius {:.6g} m",
                                     cfg.gravity.mu, cfg.gravity.planet_radius));
  s += fmt::format("  air velocity {} m/s ({:.2f} m/s)\n", vec(cfg.air_velocity), norm(cfg.air_velocity));
  for (const coupling::FreeFlightStore& st : cfg.stores) {
    const coupling::TrajectoryBody& b = st.motion;
    const Euler321 e = euler321_from_matrix(cfd_to_gandc * to_matrix(b.attitude) * cfd_to_gandc);
    s += fmt::format(
        "  store '{}' (body '{}'): mass {:.6g} kg, CG {} m, yaw/pitch/roll {:.2f}/{:.2f}/{:.2f} deg, "
        "released at {} s",
        b.body.name, flow_body_name(cfg, st.flow_body), b.body.main.mass, vec(b.body.cg), e.yaw / deg,
        e.pitch / deg, e.roll / deg, b.release_time);
    if (norm(b.velocity) > 0.0 || norm(b.omega) > 0.0)
      s += fmt::format(" at {} m/s, {} rad/s", vec(b.velocity), vec(b.omega));
    s += '\n';
    for (std::size_t c = 0; c < b.body.components.size(); ++c) {
      const motion::HingedComponent& h = b.body.components[c];
      const int fb = c < st.component_flow_body.size() ? st.component_flow_body[c] : -1;
      s += fmt::format(
          "    component '{}': {:.6g} kg, {} hinge{}, {}\n", h.name, h.mass.mass, name_of(h.mode),
          h.mode == motion::HingeMode::prescribed ? fmt::format(", {} cycle(s)", h.cycles.size()) : "",
          fb >= 0 ? fmt::format("grids of body '{}'", flow_body_name(cfg, fb))
                  : std::string("no grids (mass only)"));
    }
    for (const motion::Ejector& ej : b.ejectors)
      s += fmt::format("    ejector '{}': force vs {}\n", ej.name, name_of(ej.table));
  }
  if (cfg.captive.enabled)
    s += fmt::format(
        "  captive phase: until the loads' standard deviations over {} steps are at most {} N and {} N m "
        "(at most {} steps)\n",
        cfg.captive.window, vec(cfg.captive.force_limit), vec(cfg.captive.moment_limit),
        cfg.captive.max_steps);
  if (!cfg.initial_solution.empty())
    s += fmt::format("  initial solution {}\n", cfg.initial_solution.string());
  s += fmt::format("  telemetry in {} units every {} step(s)", name_of(cfg.units), cfg.telemetry_every);
  if (cfg.snapshot_every > 0) s += fmt::format("; snapshots every {} step(s)", cfg.snapshot_every);
  s += '\n';
  return s;
}

}  // namespace freeflight::deck
