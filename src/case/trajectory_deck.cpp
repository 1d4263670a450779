#include "case/trajectory_deck.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "case/aero_table_csv.hpp"
#include "case/motion_deck.hpp"
#include "core/constants.hpp"

namespace freeflight::deck {

namespace {

using coupling::TrajectoryBody;
using coupling::TrajectoryConfig;

// Steps of a trajectory: 10^8 is far beyond any separation (seconds at 10^-4 s), and its telemetry alone
// would fill tens of GB; a time step that implies more (10^302 was accepted) is a slip.
constexpr double max_steps = 1e8;

// Positions of a trajectory deck are in metres (a bare number) or carry their unit.
Vec3 metres(const Table& t, std::string_view key) { return t.vec3(key, Dimension::length); }

void aero(const Table& root, TrajectoryBody& b) {
  const std::optional<Table> a = root.optional_table("aero");
  if (!a) return;
  b.loads = a->choice_or("model", coupling::LoadSource::none);
  if (b.loads == coupling::LoadSource::none) return;
  const std::filesystem::path table = a->file_path("table");
  if (a->has("damping")) {
    b.aero_table = read_aero_table(table, a->file_path("damping"));
  } else {
    b.aero_table = read_aero_table(table);
  }
  try {
    motion::validate(b.aero_table);
  } catch (const std::invalid_argument& e) {
    a->fail("table", e.what());
  }
  b.aero_reference.area = finite_quantity(*a, "reference_area", Dimension::area);
  a->expect(b.aero_reference.area > 0.0, "reference_area", "a positive area");
  b.aero_reference.length = finite_quantity(*a, "reference_length", Dimension::length);
  a->expect(b.aero_reference.length > 0.0, "reference_length", "a positive length");
  b.aero_reference.moment_reference_body =
      finite_vec3_or(*a, "moment_reference", Dimension::length, b.body.cg);
  b.aero_update = a->choice_or("update", coupling::AeroUpdate::per_stage);
}

}  // namespace

coupling::TrajectoryConfig parse_trajectory_case(const Table& root) {
  using constants::deg;
  TrajectoryConfig cfg;
  TrajectoryBody b;

  const Table body = root.table("body");
  b.body.name = body.file_name_part_or("name", "store");  // names the telemetry file
  b.body.main = read_mass_properties(body);
  b.body.cg = finite_vec3(body, "cg", Dimension::length);
  b.origin = finite_vec3_or(body, "origin", Dimension::length, {});
  const CarriageState carriage = read_carriage_state(body);
  b.attitude = carriage.attitude;
  b.velocity = carriage.velocity;
  b.omega = carriage.omega;
  b.body.components = read_components(body, metres);
  ReleaseSpec release = read_release(root, metres);
  b.release_time = release.time;
  b.ejectors = std::move(release.ejectors);
  aero(root, b);

  if (const std::optional<Table> a = root.optional_table("atmosphere")) {
    cfg.atmosphere.model = a->choice_or("model", motion::AtmosphereModel::us1976);
    cfg.atmosphere.release_altitude = a->quantity_or("altitude", Dimension::length, 0.0);
    a->expect(cfg.atmosphere.release_altitude >= motion::us1976_min_altitude &&
                  cfg.atmosphere.release_altitude <= motion::us1976_max_altitude,
              "altitude", "an altitude from -5 km to 86 km (the US 1976 atmosphere's range)");
  } else {
    cfg.atmosphere.model = motion::AtmosphereModel::us1976;
  }

  cfg.gravity = read_gravity(root);

  if (const std::optional<Table> f = root.optional_table("freestream")) {
    const double a = cfg.atmosphere.at(cfg.atmosphere.release_altitude).speed_of_sound;
    if (f->has("mach") && f->has("speed")) f->fail("speed", "give either mach or speed, not both");
    double speed = 0.0;
    if (f->has("mach")) {
      cfg.mach = f->number("mach");
      // Mach 50 is far beyond any store release (as in flow decks); more is a slip.
      f->expect(cfg.mach >= 0.0 && cfg.mach < 50.0, "mach", "a finite Mach number >= 0 and below 50");
      speed = cfg.mach * a;
    } else {
      speed = f->quantity_or("speed", Dimension::velocity, 0.0);
      f->expect(std::isfinite(speed) && speed >= 0.0, "speed", "a finite speed >= 0");
      cfg.mach = speed / a;
    }
    cfg.alpha = f->quantity_or("alpha", Dimension::angle, 0.0);
    cfg.beta = f->quantity_or("beta", Dimension::angle, 0.0);
    f->expect(std::abs(cfg.alpha) < 90.0 * deg, "alpha", "an angle of attack within +-90 deg");
    f->expect(std::abs(cfg.beta) < 90.0 * deg, "beta", "a sideslip within +-90 deg");
    cfg.air_velocity = coupling::free_stream_velocity(speed, cfg.alpha, cfg.beta);
  }

  const Table tr = root.table("trajectory");
  cfg.dt = finite_quantity(tr, "dt", Dimension::time);
  tr.expect(cfg.dt > 0.0, "dt", "a positive time step");
  cfg.end_time = finite_quantity(tr, "end_time", Dimension::time);
  tr.expect(cfg.end_time > 0.0, "end_time", "a positive time");
  tr.expect(cfg.dt <= cfg.end_time, "dt", "a time step no longer than end_time");
  tr.expect(cfg.end_time / cfg.dt <= max_steps, "dt",
            fmt::format("a time step giving at most 1e8 steps up to end_time (this one gives {:.3g})",
                        cfg.end_time / cfg.dt));
  cfg.stop_at_ground = tr.boolean_or("stop_at_ground", true);
  if (tr.has("stop_below_mach")) {
    cfg.stop_below_mach = tr.number("stop_below_mach");
    tr.expect(cfg.stop_below_mach >= 0.0, "stop_below_mach", "a Mach number >= 0");
  }
  cfg.checkpoint_every = static_cast<long>(tr.integer_in_or("checkpoint_every", 0, std::int64_t(max_steps), 0,
                                                            "a number of steps >= 0 (0: only at the end)"));
  cfg.checkpoint_minutes = tr.number_or("checkpoint_minutes", 10.0);
  tr.expect(std::isfinite(cfg.checkpoint_minutes) && cfg.checkpoint_minutes >= 0.0, "checkpoint_minutes",
            "minutes of wall time >= 0 (0: by steps only)");

  const TelemetrySpec telemetry = read_telemetry(root);
  cfg.units = telemetry.units;
  cfg.telemetry_every = telemetry.every;
  cfg.bodies.push_back(std::move(b));
  return cfg;
}

}  // namespace freeflight::deck
