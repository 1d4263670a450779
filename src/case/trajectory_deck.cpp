#include "case/trajectory_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>

#include "case/aero_table_csv.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"
#include "motion/mass_properties.hpp"

namespace freeflight::deck {

namespace {

using coupling::TrajectoryBody;
using coupling::TrajectoryConfig;

bool valid_name(const std::string& s) {
  if (s.empty() || s.front() == '.') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}
constexpr std::string_view name_rule = "a name of letters, digits, '_', '-' or '.', not starting with '.'";

// Steps of a trajectory: 10^8 is far beyond any separation (seconds at 10^-4 s), and its telemetry alone
// would fill tens of GB; a time step that implies more (10^302 was accepted) is a slip.
constexpr double max_steps = 1e8;

// The largest surface gravity of any planet of the solar system is Jupiter's, 24.8 m/s^2: a larger g0 or
// mu / R^2 is a unit slip (32.2, g0 in ft/s^2 read as m/s^2; mu in ft^3/s^2 read as m^3/s^2).
constexpr double max_surface_gravity = 25.0;

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Getters that also refuse nan and inf (TOML has both), so that nothing non-finite reaches the motion.
double finite_quantity(const Table& t, std::string_view key, Dimension d) {
  const double v = t.quantity(key, d);
  t.expect(std::isfinite(v), key, "a finite value");
  return v;
}
double finite_quantity_or(const Table& t, std::string_view key, Dimension d, double fallback) {
  const double v = t.quantity_or(key, d, fallback);
  t.expect(std::isfinite(v), key, "a finite value");
  return v;
}
// (An array's raw text spans lines, so the message shows the values read.)
void expect_finite(const Table& t, std::string_view key, const Vec3& v) {
  if (!finite(v))
    t.fail(key, fmt::format("found [{}, {}, {}] (SI), expected three finite values", v.x, v.y, v.z));
}
Vec3 finite_vec3(const Table& t, std::string_view key, Dimension d) {
  const Vec3 v = t.vec3(key, d);
  expect_finite(t, key, v);
  return v;
}
Vec3 finite_vec3_or(const Table& t, std::string_view key, Dimension d, const Vec3& fallback) {
  const Vec3 v = t.vec3_or(key, d, fallback);
  expect_finite(t, key, v);
  return v;
}

std::string principal_moments(const Mat3& inertia) {
  const auto e = motion::symmetric_eigenvalues(inertia);
  return fmt::format("{:.6g}, {:.6g}, {:.6g} kg m^2", e[0], e[1], e[2]);
}

// Mass, CG and inertia of a body or component, with the physical checks: positive mass, a positive
// definite tensor, and principal moments obeying the triangle inequality. A bad tensor is reported at the
// key most likely to be wrong: the product of inertia largest relative to its two moments, or the largest
// moment.
motion::MassProperties mass_properties(const Table& t) {
  motion::MassProperties mp;
  mp.mass = t.quantity("mass", Dimension::mass);
  t.expect(std::isfinite(mp.mass) && mp.mass > 0.0, "mass", "a positive mass");
  const double ixx = t.quantity("Ixx", Dimension::inertia), iyy = t.quantity("Iyy", Dimension::inertia),
               izz = t.quantity("Izz", Dimension::inertia);
  const double ixy = t.quantity_or("Ixy", Dimension::inertia, 0.0),
               ixz = t.quantity_or("Ixz", Dimension::inertia, 0.0),
               iyz = t.quantity_or("Iyz", Dimension::inertia, 0.0);
  for (const auto& [key, v] : {std::pair{"Ixx", ixx}, {"Iyy", iyy}, {"Izz", izz}})
    t.expect(std::isfinite(v) && v > 0.0, key, "a positive moment of inertia");
  for (const auto& [key, v] : {std::pair{"Ixy", ixy}, {"Ixz", ixz}, {"Iyz", iyz}})
    t.expect(std::isfinite(v), key, "a finite product of inertia");
  mp.inertia = motion::inertia_tensor(ixx, iyy, izz, ixy, ixz, iyz);
  if (!motion::is_positive_definite(mp.inertia)) {
    const std::pair<const char*, double> products[] = {
        {"Ixy", ixy * ixy / (ixx * iyy)}, {"Ixz", ixz * ixz / (ixx * izz)}, {"Iyz", iyz * iyz / (iyy * izz)}};
    const char* key = std::max_element(std::begin(products), std::end(products), [](auto a, auto b) {
                        return a.second < b.second;
                      })->first;
    t.expect(false, key,
             fmt::format("products of inertia that leave the inertia tensor positive definite (its "
                         "eigenvalues are {})",
                         principal_moments(mp.inertia)));
  }
  if (!motion::satisfies_triangle_inequality(mp.inertia)) {
    const char* key = ixx >= iyy && ixx >= izz ? "Ixx" : (iyy >= izz ? "Iyy" : "Izz");
    t.expect(false, key,
             fmt::format("principal moments of inertia obeying the triangle inequality, none larger than "
                         "the sum of the other two (they are {})",
                         principal_moments(mp.inertia)));
  }
  return mp;
}

Vec3 unit_vector(const Table& t, std::string_view key) {
  const Vec3 v = t.vec3(key, Dimension::none);
  t.expect(finite(v) && norm(v) > 0.0, key, "a non-zero direction");
  return normalized(v);
}

std::vector<motion::MotionCycle> cycles(const Table& comp) {
  std::vector<motion::MotionCycle> out;
  const std::vector<Table> ts = comp.tables("cycle");
  if (ts.empty()) comp.fail("cycle", "a prescribed component needs at least one [[body.component.cycle]]");
  for (const Table& t : ts) {
    motion::MotionCycle c;
    c.motion_begins = finite_quantity(t, "motion_begins", Dimension::time);
    c.acceleration_ends = finite_quantity(t, "acceleration_ends", Dimension::time);
    c.deceleration_begins = finite_quantity(t, "deceleration_begins", Dimension::time);
    c.motion_ends = finite_quantity(t, "motion_ends", Dimension::time);
    c.max_rate = finite_quantity(t, "max_rate", Dimension::angular_rate);
    if (!out.empty())
      t.expect(
          c.motion_begins >= out.back().motion_ends, "motion_begins",
          fmt::format("a time at or after the previous cycle's motion_ends ({} s)", out.back().motion_ends));
    t.expect(c.acceleration_ends > c.motion_begins, "acceleration_ends", "a time after motion_begins");
    t.expect(c.deceleration_begins >= c.acceleration_ends, "deceleration_begins",
             "a time at or after acceleration_ends");
    t.expect(c.motion_ends > c.deceleration_begins, "motion_ends", "a time after deceleration_begins");
    out.push_back(c);
  }
  return out;
}

motion::HingedComponent component(const Table& t) {
  motion::HingedComponent c;
  c.name = t.string("name");
  t.expect(valid_name(c.name), "name", name_rule);
  c.mass = mass_properties(t);
  c.cg = finite_vec3(t, "cg", Dimension::length);
  c.hinge_point = finite_vec3(t, "hinge_point", Dimension::length);
  c.hinge_axis = unit_vector(t, "hinge_axis");
  c.initial_angle = finite_quantity_or(t, "initial_angle", Dimension::angle, 0.0);
  c.mode = t.choice<motion::HingeMode>("motion");
  if (c.mode == motion::HingeMode::prescribed) {
    c.cycles = cycles(t);
  } else {
    motion::FreeHinge& h = c.free;
    // Stiffness is a moment per radian and damping a moment per rad/s (SI number only).
    h.spring_stiffness = t.quantity_or("spring_stiffness", Dimension::moment, 0.0);
    t.expect(std::isfinite(h.spring_stiffness) && h.spring_stiffness >= 0.0, "spring_stiffness",
             "a finite stiffness >= 0 (moment per radian)");
    h.spring_rest_angle = finite_quantity_or(t, "spring_rest_angle", Dimension::angle, 0.0);
    h.damping = t.number_or("damping", 0.0);
    t.expect(std::isfinite(h.damping) && h.damping >= 0.0, "damping",
             "a finite damping coefficient >= 0 (N m s/rad)");
    const bool has_min = t.has("min_angle"), has_max = t.has("max_angle");
    if (has_min != has_max)
      t.fail(has_min ? "min_angle" : "max_angle", "stops need both min_angle and max_angle");
    if (has_min) {
      h.has_stops = true;
      h.min_angle = finite_quantity(t, "min_angle", Dimension::angle);
      h.max_angle = finite_quantity(t, "max_angle", Dimension::angle);
      t.expect(h.max_angle > h.min_angle, "max_angle", "an angle above min_angle");
      h.stop_stiffness = finite_quantity(t, "stop_stiffness", Dimension::moment);
      t.expect(h.stop_stiffness > 0.0, "stop_stiffness", "a positive stiffness (moment per radian)");
      h.stop_damping = t.number_or("stop_damping", 0.0);
      t.expect(std::isfinite(h.stop_damping) && h.stop_damping >= 0.0, "stop_damping",
               "a finite damping coefficient >= 0 (N m s/rad)");
    }
  }
  return c;
}

bool increasing(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) return false;
  return true;
}

motion::Ejector ejector(const Table& t) {
  motion::Ejector e;
  e.name = t.string_or("name", "ejector");
  e.point = finite_vec3(t, "point", Dimension::length);
  e.direction = unit_vector(t, "direction");
  e.table = t.choice<motion::EjectorTable>("table");
  const bool stroke = e.table == motion::EjectorTable::force_vs_stroke;
  const char* key = stroke ? "stroke" : "time";
  e.abscissa = t.quantity_list(key, stroke ? Dimension::length : Dimension::time);
  e.force = t.quantity_list("force", Dimension::force);
  t.expect(!e.abscissa.empty() && increasing(e.abscissa), key, "a non-empty, strictly increasing list");
  t.expect(e.abscissa.front() >= 0.0, key, "values >= 0");
  t.expect(e.force.size() == e.abscissa.size(), "force",
           fmt::format("{} forces, one per {} value", e.abscissa.size(), key));
  for (const double f : e.force) t.expect(std::isfinite(f), "force", "finite forces");
  // It ends at its stroke length or its end time; by default where its table ends.
  e.stroke_length = t.quantity_or("stroke_length", Dimension::length, stroke ? e.abscissa.back() : INFINITY);
  e.end_time = t.quantity_or("end_time", Dimension::time, stroke ? INFINITY : e.abscissa.back());
  t.expect(e.stroke_length > 0.0, "stroke_length", "a positive length");
  t.expect(e.end_time > 0.0, "end_time", "a positive time");
  return e;
}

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
  b.body.main = mass_properties(body);
  b.body.cg = finite_vec3(body, "cg", Dimension::length);
  b.origin = finite_vec3_or(body, "origin", Dimension::length, {});
  // Attitude, velocity and rates are given in G&C axes (x forward, y right, z down), like the telemetry;
  // the attitude is that of the body's G&C axes relative to the G&C inertial axes (core/frames.hpp).
  const Euler321 e{finite_quantity_or(body, "yaw", Dimension::angle, 0.0),
                   finite_quantity_or(body, "pitch", Dimension::angle, 0.0),
                   finite_quantity_or(body, "roll", Dimension::angle, 0.0)};
  b.attitude = Quat::from_matrix(cfd_to_gandc * to_matrix(e) * cfd_to_gandc);
  b.velocity = from_gandc(finite_vec3_or(body, "velocity", Dimension::velocity, {}));
  b.omega = from_gandc(finite_vec3_or(body, "rates", Dimension::angular_rate, {}));
  std::set<std::string> names;
  for (const Table& c : body.tables("component")) {
    b.body.components.push_back(component(c));
    c.expect(names.insert(b.body.components.back().name).second, "name",
             "a name no other component of the body has");
  }

  if (const std::optional<Table> r = root.optional_table("release")) {
    b.release_time = r->quantity_or("time", Dimension::time, 0.0);
    r->expect(std::isfinite(b.release_time) && b.release_time >= 0.0, "time", "a finite time >= 0");
    for (const Table& t : r->tables("ejector")) b.ejectors.push_back(ejector(t));
  }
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

  if (const std::optional<Table> g = root.optional_table("gravity")) {
    cfg.gravity.model = g->choice_or("model", motion::GravityModel::constant);
    cfg.gravity.g0 = g->quantity_or("g0", Dimension::acceleration, constants::g0);
    g->expect(cfg.gravity.g0 >= 0.0 && cfg.gravity.g0 <= max_surface_gravity, "g0",
              "an acceleration from 0 to 25 m/s^2 (Jupiter's surface gravity is 24.8 m/s^2, and 32.2 is g in "
              "ft/s^2: write \"32.2 ft/s^2\")");
    cfg.gravity.mu = g->quantity_or("mu", Dimension::gravitational_parameter, cfg.gravity.mu);
    g->expect(cfg.gravity.mu > 0.0, "mu", "a positive gravitational parameter (m^3/s^2)");
    cfg.gravity.planet_radius =
        finite_quantity_or(*g, "planet_radius", Dimension::length, cfg.gravity.planet_radius);
    g->expect(cfg.gravity.planet_radius > 0.0, "planet_radius", "a positive radius");
    const double surface_g = cfg.gravity.mu / (cfg.gravity.planet_radius * cfg.gravity.planet_radius);
    g->expect(
        surface_g <= max_surface_gravity, "mu",
        fmt::format("a gravitational parameter giving at most 25 m/s^2 at planet_radius (this one gives "
                    "{:.4g} m/s^2 = {:.3g} g, and a value in ft^3/s^2 needs its unit: \"... ft^3/s^2\")",
                    surface_g, surface_g / constants::g0));
  }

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

  if (const std::optional<Table> t = root.optional_table("telemetry")) {
    cfg.units = t->choice_or("units", coupling::TelemetryUnits::si);
    cfg.telemetry_every =
        static_cast<long>(t->integer_in_or("every", 1, std::int64_t(max_steps), 1, "a number of steps >= 1"));
  }
  cfg.bodies.push_back(std::move(b));
  return cfg;
}

}  // namespace freeflight::deck
