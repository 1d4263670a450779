#include "case/free_flight_deck.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "case/flow_deck.hpp"
#include "case/motion_deck.hpp"
#include "motion/atmosphere.hpp"

namespace freeflight::deck {

namespace {

using coupling::FreeFlightConfig;
using coupling::FreeFlightStore;

// Steps: as a flow deck's [time] steps (flow_deck.cpp).
constexpr std::int64_t max_steps = 100'000'000;

// A limit of the captive phase: one value for every body axis, or three (x, y, z), each positive.
Vec3 per_axis_limit(const Table& t, std::string_view key, Dimension d) {
  const toml::node* n = t.node(key);
  if (!n)
    t.fail(key, fmt::format("missing: the captive phase needs its {} limit (one value, or three: "
                            "x, y, z body axes)",
                            dimension_name(d)));
  const Vec3 v = n->is_array() ? finite_vec3(t, key, d) : Vec3{1.0, 1.0, 1.0} * finite_quantity(t, key, d);
  t.expect(v.x > 0.0 && v.y > 0.0 && v.z > 0.0, key,
           fmt::format("a positive {} limit (one value, or three: x, y, z body axes)", dimension_name(d)));
  return v;
}

coupling::CaptiveConfig read_captive(const Table& root) {
  coupling::CaptiveConfig c;
  const std::optional<Table> t = root.optional_table("captive");
  if (!t) return c;
  c.enabled = true;
  // The standard deviation of a window of one step is zero: at least two.
  c.window = long(t->integer_in_or("window", 2, max_steps, c.window, "a window of 2 or more steps"));
  c.max_steps = long(t->integer_in_or("max_steps", c.window, max_steps, std::max(c.max_steps, c.window),
                                      fmt::format("a step limit at or above window = {}", c.window)));
  // Two runs that must release at the same step (pinned against translating) whose captive flows
  // oscillate slowly would otherwise release wherever each first meets the limits.
  c.min_steps = long(t->integer_in_or("min_steps", 0, c.max_steps, c.min_steps,
                                      fmt::format("0 to max_steps = {} steps", c.max_steps)));
  c.force_limit = per_axis_limit(*t, "force_limit", Dimension::force);
  c.moment_limit = per_axis_limit(*t, "moment_limit", Dimension::moment);
  return c;
}

int flow_body_named(const coupling::FlowConfig& flow, const std::string& name) {
  for (std::size_t i = 0; i < flow.bodies.size(); ++i)
    if (flow.bodies[i].name == name) return int(i);
  return -1;
}

// Everything but the flow part; `flow` and `units` are that part, parsed.
void read_motion(const Table& root, coupling::FlowConfig& flow, const FlowUnits& units,
                 FreeFlightConfig& cfg) {
  const ReferenceScales& scales = flow.scales;
  // Deck positions are in grid units (or carry their unit), as the flow's: in metres, the inertial frame
  // being the flow grids' frame scaled to metres.
  const PositionReader metres = [&](const Table& t, std::string_view key) {
    return units.point(t, key) * scales.length;
  };

  if (!root.has("free_flight"))
    root.fail("free_flight",
              "missing: a free-flight deck needs a [free_flight] table (mode, atmosphere and "
              "end_time at least)");
  const Table ff = root.table("free_flight");
  // No defaults for these three: each changes the answer, and the deck should say which it means.
  if (!ff.has("mode"))
    ff.fail("mode",
            "missing: a free flight needs its mode, \"pinned\" (frame C follows the store) or "
            "\"translating\" (the store falls through the background)");
  cfg.mode = ff.choice<coupling::FreeFlightMode>("mode");
  if (!ff.has("atmosphere"))
    ff.fail("atmosphere",
            "missing: a free flight needs its atmosphere, \"constant\" (the release state "
            "throughout, as Beggar) or \"us1976\" (the state at the current altitude)");
  cfg.atmosphere.model = ff.choice<motion::AtmosphereModel>("atmosphere");
  if (!ff.has("end_time"))
    ff.fail("end_time", "missing: a free flight needs its time of flight, e.g. end_time = \"2.3 s\"");
  cfg.end_time = finite_quantity(ff, "end_time", Dimension::time);
  ff.expect(cfg.end_time > 0.0, "end_time", "a positive time of flight");
  cfg.motion_update = ff.choice_or("motion_update", coupling::MotionUpdate::per_step);
  cfg.stop_at_ground = ff.boolean_or("stop_at_ground", true);
  cfg.apply_loads = ff.boolean_or("apply_loads", true);
  cfg.snapshot_every = long(
      ff.integer_in_or("snapshot_every", 0, max_steps, 0, "0 (no snapshots) or a positive step interval"));
  if (ff.has("initial_solution")) {
    cfg.initial_solution = ff.file_path("initial_solution");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(cfg.initial_solution, ec))
      ff.fail(
          "initial_solution",
          fmt::format("found {}, expected a flow checkpoint file (relative to the deck): there is no file {}",
                      ff.raw("initial_solution"), cfg.initial_solution.string()));
  }

  // The step against the flight: one step longer than the whole flight is a unit slip.
  const Table time = root.table("time");
  const double dt = flow.time.controls.dt * scales.time();
  time.expect(
      dt <= cfg.end_time, "dt",
      fmt::format("a time step no longer than [free_flight] end_time = {:.6g} s (this one is {:.6g} s)",
                  cfg.end_time, dt));

  // The release altitude is the free stream's.
  const Table fs = root.table("freestream");
  if (fs.has("altitude")) {
    cfg.atmosphere.release_altitude = fs.quantity("altitude", Dimension::length);
  } else if (cfg.atmosphere.model == motion::AtmosphereModel::us1976) {
    // The 1976 state at the altitude of the deck's pressure has another temperature than the deck's: the
    // far field would jump at the first step.
    ff.fail("atmosphere", fmt::format("found {} with a free stream given by pressure and temperature, "
                                      "expected \"constant\" (or give [freestream] altitude: the US 1976 "
                                      "atmosphere needs the altitude it starts from)",
                                      ff.raw("atmosphere")));
  } else {
    try {
      cfg.atmosphere.release_altitude = us1976_pressure_altitude(units.pressure);
    } catch (const std::domain_error&) {
      fs.fail("pressure", fmt::format("found {}, expected a pressure of the US 1976 atmosphere from -5 km to "
                                      "86 km (the altitude of a free flight is that of its pressure)",
                                      fs.raw("pressure")));
    }
  }

  // The free stream: the air's velocity in I, exactly the flow's (its direction times a_inf).
  const Vec5 w = coupling::freestream_state(flow.freestream);
  cfg.air_velocity = Vec3{w[1], w[2], w[3]} * scales.speed_of_sound;

  cfg.gravity = read_gravity(root);
  const TelemetrySpec telemetry = read_telemetry(root);
  cfg.units = telemetry.units;
  cfg.telemetry_every = telemetry.every;
  cfg.captive = read_captive(root);
  const ReleaseSpec release = read_release(root, metres);

  const std::vector<Table> bodies = root.tables("body");
  if (bodies.empty())
    root.fail("body", "missing: a free-flight deck needs a [[body]] (its blocks, mass, inertia and cg)");
  for (const Table& b : bodies) {
    FreeFlightStore store;
    coupling::TrajectoryBody& m = store.motion;
    m.body.name = b.file_name_part("name");
    store.flow_body = flow_body_named(flow, m.body.name);
    const coupling::FlowBodyConfig& fb = flow.bodies[std::size_t(store.flow_body)];
    if (!b.has("mass"))
      b.fail("mass",
             "missing: a free-flight body needs its mass properties (mass, Ixx, Iyy, Izz, and Ixy, Ixz, "
             "Iyz when not zero)");
    m.body.main = read_mass_properties(b);
    m.body.cg = fb.reference_point * scales.length;  // the flow's moment point, in metres
    m.body.components = read_components(b, metres);
    for (const motion::HingedComponent& c : m.body.components)
      store.component_flow_body.push_back(flow_body_named(flow, m.body.name + "." + c.name));
    const CarriageState carriage = read_carriage_state(b);
    m.attitude = carriage.attitude;
    m.velocity = carriage.velocity;
    m.omega = carriage.omega;
    // The carriage attitude turns the body about its CG, which stays at its grid position.
    m.origin = m.body.cg - rotate(m.attitude, m.body.cg);
    m.release_time = release.time;
    m.ejectors = release.ejectors;
    m.loads = coupling::LoadSource::none;  // the flow gives them
    cfg.stores.push_back(std::move(store));
  }

  if (cfg.mode == coupling::FreeFlightMode::pinned) {
    flow.frame.follow_body = cfg.stores.front().flow_body;
  } else {
    // A pinned background is sized around the store's carriage position: the store would fall out of it.
    const std::vector<Table> stores = root.tables("store");
    for (std::size_t s = 0; s < flow.stores.size() && s < stores.size(); ++s) {
      const auto& bg = flow.stores[s].background;
      if (!bg || bg->kind != grid::BackgroundKind::pinned) continue;
      const std::optional<Table> g = stores[s].optional_table("background");
      const Table& at = g ? *g : stores[s];
      at.fail("kind",
              fmt::format("found kind = \"pinned\" (no fall distance) in a translating free flight "
                          "([free_flight] mode = {}): the store would fall out of its background, "
                          "expected kind = \"translating\" with a fall_distance, or mode = \"pinned\"",
                          ff.raw("mode")));
    }
    // The core each store's translating background holds it in (grid units to metres).
    const double m_per_grid_unit = flow.grid_scale * scales.length;
    for (FreeFlightStore& st : cfg.stores)
      for (const int b : flow.bodies[std::size_t(st.flow_body)].blocks) {
        const coupling::FlowBlockConfig& bc = flow.blocks[std::size_t(b)];
        if (bc.source != coupling::BlockSource::store || bc.store < 0) continue;
        const coupling::StoreConfig& sc = flow.stores[std::size_t(bc.store)];
        if (!sc.background_core || !sc.background || sc.background->kind != grid::BackgroundKind::translating)
          continue;
        st.translating_core = coupling::BackgroundCore{sc.background_core->lo * m_per_grid_unit,
                                                       sc.background_core->hi * m_per_grid_unit,
                                                       sc.background_core->radius * m_per_grid_unit};
        break;
      }
  }
}

}  // namespace

double us1976_pressure_altitude(double pressure) {
  double lo = motion::us1976_min_altitude, hi = motion::us1976_max_altitude;
  if (!(pressure <= motion::us1976(lo).pressure && pressure >= motion::us1976(hi).pressure))
    throw std::domain_error("pressure outside the US 1976 atmosphere");
  // The pressure falls with altitude: bisection to the last bit (about 60 halvings of 91 km).
  while (true) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (motion::us1976(mid).pressure > pressure ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

coupling::FreeFlightConfig parse_free_flight_case(const Table& root) {
  FreeFlightConfig cfg;
  FlowDeckOptions options;
  options.free_flight = true;
  options.read_rest = [&](coupling::FlowConfig& flow, const FlowUnits& units) {
    read_motion(root, flow, units, cfg);
  };
  cfg.flow = parse_flow_case(root, options);
  return cfg;
}

}  // namespace freeflight::deck
