// A free-flight deck (case/free_flight_deck.hpp; issue 11) read into coupling::FreeFlightConfig: every
// number of tests/case/data/free_flight_generic.toml (the generic store of thesis Appendix B.4, pinned, in
// inches, pounds and slugs) in SI and in the inertial CFD frame, the flow part as a flow deck would read it,
// and the variants the data deck does not take (translating mode, a free stream by pressure and
// temperature, a cg given for the main body). The refusals are bad decks (tests/case/bad/free_flight_*).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>

#include "case/case.hpp"
#include "case/deck_table.hpp"
#include "case/free_flight_deck.hpp"
#include "core/constants.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"
#include "core/freestream_direction.hpp"
#include "coupling/free_flight.hpp"
#include "motion/atmosphere.hpp"

using namespace freeflight;
using namespace freeflight::deck;

namespace {

namespace fs = std::filesystem;
namespace c = constants;

const fs::path data_dir = fs::path(FREEFLIGHT_SOURCE_DIR) / "tests/case/data";
const fs::path data_deck = data_dir / "free_flight_generic.toml";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The data deck with `from` replaced by `to` (each must occur once), parsed as if it lay in the data folder
// (its initial_solution is found there).
coupling::FreeFlightConfig parse_variant(std::initializer_list<std::pair<std::string, std::string>> edits) {
  std::string text = read_text(data_deck);
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const auto d = Deck::parse(text, data_dir / "variant.toml");
  const Table info = d->root().table("case");  // read by load_case before the sections
  info.string("type");
  info.string_or("name", "");
  info.string_or("description", "");
  coupling::FreeFlightConfig cfg = parse_free_flight_case(d->root());
  d->finish();
  return cfg;
}

// Round-off of a product or quotient of a few doubles (unit factors, grid_scale * L_ref): relative 1e-14
// is a few ulps of slack.
constexpr double ulps = 1e-14;

void expect_near_vec(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

}  // namespace

TEST(FreeFlightDeck, TheDataDeckReadsToItsNumbersInSi) {
  const Case cs = load_case(data_deck);
  ASSERT_EQ(cs.type, CaseType::free_flight);
  ASSERT_TRUE(cs.free_flight);
  const coupling::FreeFlightConfig& cfg = *cs.free_flight;
  // The grid commands see the free flight's flow part as a flow case.
  ASSERT_EQ(cs.flow.get(), &cfg.flow);

  const coupling::FlowConfig& flow = cfg.flow;
  ASSERT_TRUE(flow.scales.dimensional);
  const double L = flow.scales.length;
  EXPECT_NEAR(L, 2.26 * c::inch, 2.26 * c::inch * ulps);
  EXPECT_EQ(flow.time.integrator, flow::Integrator::bdf2);  // the free-flight default
  EXPECT_NEAR(flow.time.controls.dt * flow.scales.time(), 1e-3, 1e-3 * ulps);

  // The bodies: the store (body and interface blocks), then each component with grids, "<body>.<name>";
  // every pose source fixed (the 6-DOF drives them); moment points the CGs (flow units).
  ASSERT_EQ(flow.bodies.size(), 5u);
  EXPECT_EQ(flow.bodies[0].name, "store");
  for (int f = 1; f <= 4; ++f) EXPECT_EQ(flow.bodies[std::size_t(f)].name, fmt::format("store.fin{}", f));
  for (const coupling::FlowBodyConfig& b : flow.bodies)
    EXPECT_TRUE(std::holds_alternative<motion::FixedPose>(b.motion)) << b.name;
  EXPECT_EQ(flow.bodies[0].blocks.size(), 5u);  // four body quadrants and the interface mesh
  ASSERT_EQ(flow.bodies[1].blocks.size(), 1u);
  const double grid_scale = flow.grid_scale;                                            // in / L_ref
  expect_near_vec(flow.bodies[0].reference_point, Vec3{4.0, 0, 0} * grid_scale, ulps);  // the preset's CG
  expect_near_vec(flow.bodies[1].reference_point, Vec3{7.6, 1.2, 1.2} * grid_scale, ulps);
  // A component's reference area and length: its own, or the main body's.
  EXPECT_NEAR(flow.bodies[1].reference_area, 3.17 / (2.26 * 2.26), ulps);
  EXPECT_NEAR(flow.bodies[1].reference_length, 1.5 / 2.26, ulps);
  EXPECT_EQ(flow.bodies[2].reference_area, flow.bodies[0].reference_area);
  EXPECT_EQ(flow.bodies[2].reference_length, flow.bodies[0].reference_length);
  // Pinned: frame C follows the first store's body.
  EXPECT_EQ(cfg.mode, coupling::FreeFlightMode::pinned);
  ASSERT_EQ(cfg.stores.size(), 1u);
  const coupling::FreeFlightStore& st = cfg.stores[0];
  EXPECT_EQ(st.flow_body, 0);
  EXPECT_EQ(flow.frame.follow_body, 0);

  // The motion, SI.
  const coupling::TrajectoryBody& m = st.motion;
  EXPECT_EQ(m.body.name, "store");
  EXPECT_EQ(m.loads, coupling::LoadSource::none);
  EXPECT_NEAR(m.body.main.mass, 25.0 * c::pound_mass, 25.0 * c::pound_mass * ulps);
  const double slug_ft2 = c::slug * c::foot * c::foot;
  EXPECT_NEAR(m.body.main.inertia(1, 1), 0.0364 * slug_ft2, 0.0364 * slug_ft2 * ulps);
  // cg = 4.0 in (grid units) -> metres, through grid_scale * L_ref.
  expect_near_vec(m.body.cg, {4.0 * c::inch, 0, 0}, 4.0 * c::inch * ulps);
  // Pitch 5 deg nose up: the nose (G&C x, CFD -x) turns toward +y; the CG stays where the grid has it.
  const Vec3 nose = rotate(m.attitude, Vec3{-1, 0, 0});
  expect_near_vec(nose, {-std::cos(5 * c::deg), std::sin(5 * c::deg), 0}, ulps);
  expect_near_vec(rotate(m.attitude, m.body.cg) + m.origin, m.body.cg, ulps);
  // Release velocity and rates in G&C axes: 10 ft/s forward (CFD -x), q = 2 deg/s (CFD body -z).
  expect_near_vec(m.velocity, {-10 * c::foot, 0, 0}, ulps);
  expect_near_vec(m.omega, {0, 0, -2 * c::deg}, ulps);
  EXPECT_NEAR(m.release_time, 0.01, 0.01 * ulps);
  ASSERT_EQ(m.ejectors.size(), 1u);
  expect_near_vec(m.ejectors[0].point, Vec3{3.0, 1.13, 0.0} * c::inch, ulps);
  EXPECT_NEAR(m.ejectors[0].force[0], 100 * c::pound_force, 100 * c::pound_force * ulps);

  // Components: positions in grid units -> metres; the ones with grids name their flow bodies.
  ASSERT_EQ(m.body.components.size(), 5u);
  ASSERT_EQ(st.component_flow_body.size(), 5u);
  for (int f = 0; f < 4; ++f) EXPECT_EQ(st.component_flow_body[std::size_t(f)], f + 1);
  EXPECT_EQ(st.component_flow_body[4], -1);  // the ballast: mass only
  const motion::HingedComponent& fin1 = m.body.components[0];
  EXPECT_EQ(fin1.name, "fin1");
  EXPECT_NEAR(fin1.mass.mass, c::pound_mass, c::pound_mass * ulps);
  expect_near_vec(fin1.cg, Vec3{7.6, 1.2, 1.2} * c::inch, ulps);
  expect_near_vec(fin1.hinge_point, Vec3{8.25, 0, 0} * c::inch, ulps);
  expect_near_vec(fin1.hinge_axis, Vec3{0, 1, 1} / std::sqrt(2.0), ulps);
  EXPECT_EQ(fin1.mode, motion::HingeMode::prescribed);
  ASSERT_EQ(fin1.cycles.size(), 1u);
  EXPECT_NEAR(fin1.cycles[0].max_rate, 0.9, ulps);
  EXPECT_EQ(m.body.components[1].mode, motion::HingeMode::free);
  EXPECT_NEAR(m.body.components[1].free.spring_stiffness, 2 * c::pound_force * c::foot, ulps);
  // The mount is the identity: the fin grids are in the main body's frame at zero hinge angle.
  expect_near_vec(fin1.mount.apply(Vec3{1, 2, 3}), {1, 2, 3}, 0.0);
  expect_near_vec(m.body.components[4].cg, Vec3{2.0, 0, 0} * c::inch, ulps);  // "2 in" with its unit

  // The air: Mach 0.6 at 20,000 ft along the flow's alpha = 2 deg, exactly the flow's free stream.
  EXPECT_EQ(cfg.atmosphere.model, motion::AtmosphereModel::us1976);
  EXPECT_NEAR(cfg.atmosphere.release_altitude, 20000 * c::foot, 20000 * c::foot * ulps);
  const double a = motion::us1976(20000 * c::foot).speed_of_sound;
  EXPECT_NEAR(flow.scales.speed_of_sound, a, a * ulps);
  const Vec3 air = 0.6 * a * freestream_direction(2 * c::deg, 0.0);
  // 1e-12 relative (the task's bound): the flow's non-dimensional state times a_inf against mach * a.
  expect_near_vec(cfg.air_velocity, air, 1e-12 * norm(air));

  // The rest of [free_flight], [captive], [gravity], [telemetry].
  EXPECT_NEAR(cfg.end_time, 1.4, 1.4 * ulps);
  EXPECT_EQ(cfg.motion_update, coupling::MotionUpdate::per_sub_iteration);
  EXPECT_FALSE(cfg.stop_at_ground);
  EXPECT_TRUE(cfg.apply_loads);
  EXPECT_EQ(cfg.snapshot_every, 50);
  EXPECT_EQ(cfg.initial_solution, data_dir / "free_flight_captive.checkpoint");
  EXPECT_NE(std::find(cs.input_files.begin(), cs.input_files.end(), cfg.initial_solution),
            cs.input_files.end());
  EXPECT_TRUE(cfg.captive.enabled);
  EXPECT_EQ(cfg.captive.window, 20);
  EXPECT_EQ(cfg.captive.max_steps, 300);
  EXPECT_EQ(cfg.captive.min_steps, 50);
  expect_near_vec(cfg.captive.force_limit, Vec3{5, 5, 5} * c::pound_force, ulps);
  expect_near_vec(cfg.captive.moment_limit, Vec3{1, 2, 3} * c::pound_force * c::foot, ulps);
  EXPECT_NEAR(cfg.gravity.g0, 32.174 * c::foot, ulps);
  EXPECT_EQ(cfg.units, coupling::TelemetryUnits::imperial);
  EXPECT_EQ(cfg.telemetry_every, 5);

  // `freeflight check` shows the motion after the flow (coupling's summary of the free flight).
  const std::string s = summarize(cs);
  EXPECT_NE(s.find("free flight: pinned mode"), std::string::npos) << s;
  EXPECT_NE(s.find("body 2 'store.fin1'"), std::string::npos) << s;
}

TEST(FreeFlightDeck, TranslatingModeLeavesFrameCAtRestAndTakesDefaults) {
  const coupling::FreeFlightConfig cfg = parse_variant({
      {"kind = \"pinned\"", "kind = \"translating\"\n  fall_distance = 40.0"},
      {"mode = \"pinned\"", "mode = \"translating\""},
      {"motion_update = \"newton\"\n", ""},
      {"stop_at_ground = false\n", ""},
      {"initial_solution = \"free_flight_captive.checkpoint\"\n", "apply_loads = false\n"},
      {"[captive]\nwindow = 20\nmax_steps = 300\nmin_steps = 50\nforce_limit = \"5 lbf\"\n"
       "moment_limit = [\"1 ft*lbf\", \"2 ft*lbf\", \"3 ft*lbf\"]\n",
       ""},
      {"[gravity]\ng0 = \"32.174 ft/s^2\"\n", ""},
  });
  EXPECT_EQ(cfg.mode, coupling::FreeFlightMode::translating);
  EXPECT_EQ(cfg.flow.frame.follow_body, -1);
  EXPECT_EQ(cfg.motion_update, coupling::MotionUpdate::per_step);
  EXPECT_TRUE(cfg.stop_at_ground);
  EXPECT_FALSE(cfg.apply_loads);
  EXPECT_TRUE(cfg.initial_solution.empty());
  EXPECT_FALSE(cfg.captive.enabled);
  // The translating background's core, in metres, for the run's check that the store stays in it.
  ASSERT_TRUE(cfg.stores[0].translating_core.has_value());
  ASSERT_TRUE(cfg.flow.stores[0].background_core.has_value());
  const double m = cfg.flow.grid_scale * cfg.flow.scales.length;
  EXPECT_DOUBLE_EQ(cfg.stores[0].translating_core->lo.y, cfg.flow.stores[0].background_core->lo.y * m);
  EXPECT_DOUBLE_EQ(cfg.stores[0].translating_core->radius, cfg.flow.stores[0].background_core->radius * m);
  EXPECT_GT(cfg.stores[0].translating_core->radius, 0.0);
  EXPECT_EQ(cfg.gravity.g0, c::g0);
}

TEST(FreeFlightDeck, AGivenCgIsTheMomentPointInGridUnits) {
  const coupling::FreeFlightConfig cfg =
      parse_variant({{"blocks = [\"store.body\", \"store.interface\"]   # cg: the preset's, 4.0 in",
                      "blocks = [\"store.body\", \"store.interface\"]\ncg = [4.5, 0.0, 0.25]"}});
  expect_near_vec(cfg.flow.bodies[0].reference_point, Vec3{4.5, 0.0, 0.25} * cfg.flow.grid_scale, ulps);
  expect_near_vec(cfg.stores[0].motion.body.cg, Vec3{4.5, 0.0, 0.25} * c::inch, ulps);
  // The rotation is about the CG: it keeps its grid position.
  const coupling::TrajectoryBody& m = cfg.stores[0].motion;
  expect_near_vec(rotate(m.attitude, m.body.cg) + m.origin, m.body.cg, ulps);
}

TEST(FreeFlightDeck, AComponentsBodySharesItsBodysOversetGroup) {
  // The store and its hinged parts form one super dynamic group: the group of the [[body]], for the
  // bodies of its components too (each flow body indexes body_group, not each [[body]] table).
  const coupling::FreeFlightConfig cfg = parse_variant(
      {{"reference_area = \"4.0115 in^2\"", "reference_area = \"4.0115 in^2\"\ngroup = \"store\""}});
  ASSERT_EQ(cfg.flow.overset.body_group.size(), cfg.flow.bodies.size());
  for (const int g : cfg.flow.overset.body_group) EXPECT_EQ(g, 0);
  ASSERT_EQ(cfg.flow.overset.group_names.size(), 1u);
  EXPECT_EQ(cfg.flow.overset.group_names[0], "store");
}

TEST(FreeFlightDeck, AStoreWithComponentsAndNoGroupFormsAGroupOfItsOwn) {
  // Its flow body and its components' share one group, named after it: the donor search treats them
  // as one assembly (overset/assembly.hpp).
  const coupling::FreeFlightConfig cfg = parse_variant({});
  ASSERT_GT(cfg.flow.bodies.size(), 1u);
  ASSERT_EQ(cfg.flow.overset.body_group.size(), cfg.flow.bodies.size());
  for (const int g : cfg.flow.overset.body_group) EXPECT_EQ(g, 0);
  ASSERT_EQ(cfg.flow.overset.group_names.size(), 1u);
  EXPECT_EQ(cfg.flow.overset.group_names[0], cfg.stores[0].motion.body.name + " and its components");
}

TEST(FreeFlightDeck, PressureAndTemperatureGiveTheAltitudeOfTheirPressure) {
  // The US 1976 state at 3000 m, given by its pressure and temperature: the release altitude comes back.
  const motion::AtmosphereState air = motion::us1976(3000.0);
  const coupling::FreeFlightConfig cfg = parse_variant(
      {{"altitude = \"20000 ft\"",
        fmt::format("pressure = \"{:.17g} Pa\"\ntemperature = \"{:.17g} K\"", air.pressure, air.temperature)},
       {"atmosphere = \"us1976\"", "atmosphere = \"constant\""}});
  EXPECT_EQ(cfg.atmosphere.model, motion::AtmosphereModel::constant);
  // Bisection to the last bit of the altitude; the pressure's slope (~0.1 Pa/m here) leaves ~1e-9 m.
  EXPECT_NEAR(cfg.atmosphere.release_altitude, 3000.0, 1e-6);
  EXPECT_NEAR(us1976_pressure_altitude(motion::us1976(-4000.0).pressure), -4000.0, 1e-6);
  EXPECT_NEAR(us1976_pressure_altitude(motion::us1976(80000.0).pressure), 80000.0, 1e-6);
  EXPECT_THROW(us1976_pressure_altitude(2e5), std::domain_error);
}

TEST(FreeFlightDeck, SeveralStoresInThePinnedModeFollowTheFirst) {
  // A second body: a small box of its own, CG given (no preset to take it from).
  std::string faces;
  for (const char* f : {"imin", "imax", "jmin", "jmax", "kmin", "kmax"})
    faces += fmt::format("  [[block.boundary]]\n  kind = \"overset\"\n  face = \"{}\"\n", f);
  const coupling::FreeFlightConfig cfg = parse_variant({{"[release]", fmt::format(R"([[block]]
name = "crate"
generator = "box"
cells = [4, 4, 4]
lo = [10.0, -4.0, -1.0]
hi = [12.0, -2.0, 1.0]
{}
[[body]]
name = "crate"
blocks = ["crate"]
cg = [11.0, -3.0, 0.0]
mass = "2 kg"
Ixx = 0.01
Iyy = 0.01
Izz = 0.01

[release])",
                                                                                  faces)}});
  ASSERT_EQ(cfg.stores.size(), 2u);
  EXPECT_EQ(cfg.stores[1].motion.body.name, "crate");
  EXPECT_EQ(cfg.flow.bodies[std::size_t(cfg.stores[1].flow_body)].name, "crate");
  EXPECT_EQ(cfg.flow.frame.follow_body, cfg.stores[0].flow_body);
  expect_near_vec(cfg.stores[1].motion.body.cg, Vec3{11.0, -3.0, 0.0} * c::inch, ulps);
  EXPECT_EQ(cfg.stores[1].motion.release_time, cfg.stores[0].motion.release_time);  // one [release]
  EXPECT_TRUE(cfg.stores[1].motion.body.components.empty());
}
