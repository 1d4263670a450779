#include "case/motion_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <string>

#include "core/constants.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"

namespace freeflight::deck {

namespace {

bool valid_name(const std::string& s) {
  if (s.empty() || s.front() == '.') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}
constexpr std::string_view name_rule = "a name of letters, digits, '_', '-' or '.', not starting with '.'";

// Steps between telemetry rows: as many as a trajectory may have (trajectory_deck.cpp).
constexpr std::int64_t max_steps = 100'000'000;

// The largest surface gravity of any planet of the solar system is Jupiter's, 24.8 m/s^2: a larger g0 or
// mu / R^2 is a unit slip (32.2, g0 in ft/s^2 read as m/s^2; mu in ft^3/s^2 read as m^3/s^2).
constexpr double max_surface_gravity = 25.0;

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// (An array's raw text spans lines, so the message shows the values read.)
void expect_finite(const Table& t, std::string_view key, const Vec3& v) {
  if (!finite(v))
    t.fail(key, fmt::format("found [{}, {}, {}] (SI), expected three finite values", v.x, v.y, v.z));
}

std::string principal_moments(const Mat3& inertia) {
  const auto e = motion::symmetric_eigenvalues(inertia);
  return fmt::format("{:.6g}, {:.6g}, {:.6g} kg m^2", e[0], e[1], e[2]);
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

motion::HingedComponent component(const Table& t, const PositionReader& position) {
  motion::HingedComponent c;
  c.name = t.string("name");
  t.expect(valid_name(c.name), "name", name_rule);
  c.mass = read_mass_properties(t);
  c.cg = position(t, "cg");
  expect_finite(t, "cg", c.cg);
  c.hinge_point = position(t, "hinge_point");
  expect_finite(t, "hinge_point", c.hinge_point);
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

motion::Ejector ejector(const Table& t, const PositionReader& position) {
  motion::Ejector e;
  e.name = t.string_or("name", "ejector");
  e.point = position(t, "point");
  expect_finite(t, "point", e.point);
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

}  // namespace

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

// A bad tensor is reported at the key most likely to be wrong: the product of inertia largest relative
// to its two moments, or the largest moment.
motion::MassProperties read_mass_properties(const Table& t) {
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

std::vector<motion::HingedComponent> read_components(const Table& body, const PositionReader& position) {
  std::vector<motion::HingedComponent> out;
  std::set<std::string> names;
  for (const Table& c : body.tables("component")) {
    out.push_back(component(c, position));
    c.expect(names.insert(out.back().name).second, "name", "a name no other component of the body has");
  }
  return out;
}

CarriageState read_carriage_state(const Table& body) {
  // Attitude, velocity and rates are given in G&C axes (x forward, y right, z down), like the telemetry;
  // the attitude is that of the body's G&C axes relative to the G&C inertial axes (core/frames.hpp).
  const Euler321 e{finite_quantity_or(body, "yaw", Dimension::angle, 0.0),
                   finite_quantity_or(body, "pitch", Dimension::angle, 0.0),
                   finite_quantity_or(body, "roll", Dimension::angle, 0.0)};
  CarriageState s;
  s.attitude = Quat::from_matrix(cfd_to_gandc * to_matrix(e) * cfd_to_gandc);
  s.velocity = from_gandc(finite_vec3_or(body, "velocity", Dimension::velocity, {}));
  s.omega = from_gandc(finite_vec3_or(body, "rates", Dimension::angular_rate, {}));
  return s;
}

ReleaseSpec read_release(const Table& root, const PositionReader& position) {
  ReleaseSpec out;
  if (const std::optional<Table> r = root.optional_table("release")) {
    out.time = r->quantity_or("time", Dimension::time, 0.0);
    r->expect(std::isfinite(out.time) && out.time >= 0.0, "time", "a finite time >= 0");
    for (const Table& t : r->tables("ejector")) out.ejectors.push_back(ejector(t, position));
  }
  return out;
}

motion::Gravity read_gravity(const Table& root) {
  motion::Gravity gravity;
  const std::optional<Table> g = root.optional_table("gravity");
  if (!g) return gravity;
  gravity.model = g->choice_or("model", motion::GravityModel::constant);
  gravity.g0 = g->quantity_or("g0", Dimension::acceleration, constants::g0);
  g->expect(gravity.g0 >= 0.0 && gravity.g0 <= max_surface_gravity, "g0",
            "an acceleration from 0 to 25 m/s^2 (Jupiter's surface gravity is 24.8 m/s^2, and 32.2 is g in "
            "ft/s^2: write \"32.2 ft/s^2\")");
  gravity.mu = g->quantity_or("mu", Dimension::gravitational_parameter, gravity.mu);
  g->expect(gravity.mu > 0.0, "mu", "a positive gravitational parameter (m^3/s^2)");
  gravity.planet_radius = finite_quantity_or(*g, "planet_radius", Dimension::length, gravity.planet_radius);
  g->expect(gravity.planet_radius > 0.0, "planet_radius", "a positive radius");
  const double surface_g = gravity.mu / (gravity.planet_radius * gravity.planet_radius);
  g->expect(surface_g <= max_surface_gravity, "mu",
            fmt::format("a gravitational parameter giving at most 25 m/s^2 at planet_radius (this one gives "
                        "{:.4g} m/s^2 = {:.3g} g, and a value in ft^3/s^2 needs its unit: \"... ft^3/s^2\")",
                        surface_g, surface_g / constants::g0));
  return gravity;
}

TelemetrySpec read_telemetry(const Table& root) {
  TelemetrySpec out;
  if (const std::optional<Table> t = root.optional_table("telemetry")) {
    out.units = t->choice_or("units", coupling::TelemetryUnits::si);
    out.every = static_cast<long>(t->integer_in_or("every", 1, max_steps, 1, "a number of steps >= 1"));
  }
  return out;
}

}  // namespace freeflight::deck
