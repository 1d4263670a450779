#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "case/body_deck.hpp"
#include "case/deck_table.hpp"
#include "case/flow_deck.hpp"
#include "case/pose_table_csv.hpp"
#include "core/constants.hpp"
#include "core/euler.hpp"

using namespace freeflight;
using namespace freeflight::deck;
namespace fs = std::filesystem;

namespace {

fs::path test_dir() {
  const fs::path dir = fs::temp_directory_path() / "ff_test_body_deck";
  fs::create_directories(dir);
  return dir;
}

// A box block `name` at x from x0 to x0 + 1 whose imin face is `first` and the rest far field.
std::string box(std::string_view name, double x0, std::string_view first, std::string_view first_extra = "") {
  std::string s = fmt::format(
      "[[block]]\nname = \"{}\"\ngenerator = \"box\"\ncells = [4, 4, 2]\nlo = [{}, 0, 0]\nhi = [{}, 1, 1]\n",
      name, x0, x0 + 1);
  const char* faces[] = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
  for (int f = 0; f < 6; ++f)
    s += fmt::format("  [[block.boundary]]\n  kind = \"{}\"\n  face = \"{}\"\n{}",
                     f == 0 ? first : "farfield", faces[f], f == 0 ? first_extra : "");
  return s;
}

coupling::FlowConfig parse_in_dir(const std::string& text) {
  const auto d = Deck::parse(text, test_dir() / "bodies.toml");
  d->root().table("case").string("type");  // read by load_case before the flow sections
  return parse_flow_case(d->root());
}

std::string error_of(const std::string& text) {
  try {
    parse_in_dir(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* head = "[case]\ntype = \"flow\"\n[freestream]\nmach = 0.8\n";
const char* unsteady =
    "[time]\nintegrator = \"bdf2\"\nsteps = 4\ndt = 0.1\n[[time.schedule]]\nat_step = 3\ndt = 0.2\n";

}  // namespace

// Three blocks: a background with a wall counted in the store's loads, a store replaying a pose table, a
// fin oscillating at a reduced frequency; the frame follows the store.
TEST(BodyDeck, BodiesFrameAndWallTagsAreRead) {
  std::ofstream(test_dir() / "store_poses.csv") << "# a sting sweep\n"
                                                   "time,x,y,z,yaw,pitch,roll\n"
                                                   "0,0,0,0,0,0,0\n"
                                                   "0.3,0.1,0,0,90,0,0\n"
                                                   "0.7,0.2,-0.1,0,90,10,0\n";
  const std::string text = std::string(head) + box("background", 0, "tangent_wall", "  body = \"store\"\n") +
                           box("store", 3, "tangent_wall") + box("fin", 6, "tangent_wall") + R"(
[[body]]
name = "store"
blocks = ["store"]
reference_point = [3.5, 0.5, 0.5]
reference_area = 0.25
reference_length = 2
[body.motion]
kind = "table"
file = "store_poses.csv"
attitude = "euler321"
angle_unit = "deg"

[[body]]
name = "fin"
blocks = [3]
reference_length = 2
[body.motion]
kind = "oscillation"
axis = [0, 0, 2]
amplitude = "1 deg"
mean_angle = "2 deg"
reduced_frequency = 0.1
plunge_amplitude = 0.05

[frame]
follow = "store"
)" + unsteady;
  const coupling::FlowConfig c = parse_in_dir(text);
  ASSERT_EQ(c.bodies.size(), 2u);
  const coupling::FlowBodyConfig& store = c.bodies[0];
  EXPECT_EQ(store.name, "store");
  EXPECT_EQ(store.blocks, std::vector<int>{1});
  EXPECT_EQ(store.reference_point, (Vec3{3.5, 0.5, 0.5}));
  EXPECT_EQ(store.reference_area, 0.25);
  EXPECT_EQ(store.reference_length, 2.0);
  EXPECT_NE(store.origin.find("bodies.toml:"), std::string::npos);
  const motion::PoseTable& table = std::get<motion::PoseTable>(store.motion);
  EXPECT_EQ(table.time, (std::vector<double>{0.0, 0.3, 0.7}));
  EXPECT_EQ(table.position[2], (Vec3{0.2, -0.1, 0.0}));
  // Row 3: yaw 90 deg about grid z, then pitch 10 deg about the new y (core/euler.hpp).
  const Quat want = to_quat(Euler321{90 * constants::deg, 10 * constants::deg, 0.0});
  EXPECT_NEAR(norm(rotate(table.attitude[2], {1, 0, 0}) - rotate(want, {1, 0, 0})), 0.0, 1e-15);
  EXPECT_NEAR(norm(rotate(table.attitude[2], {1, 0, 0}) -
                   Vec3{0.0, std::cos(10 * constants::deg), -std::sin(10 * constants::deg)}),
              0.0, 1e-15);

  const coupling::FlowBodyConfig& fin = c.bodies[1];
  EXPECT_EQ(fin.blocks, std::vector<int>{2});
  const motion::OscillationMotion& o = std::get<motion::OscillationMotion>(fin.motion);
  EXPECT_EQ(o.axis, (Vec3{0, 0, 1}));
  EXPECT_NEAR(o.amplitude, constants::deg, 1e-17);
  EXPECT_NEAR(o.mean_angle, 2 * constants::deg, 1e-17);
  // k = omega L / (2 V): omega = 2 k V / L = 2 0.1 0.8 / 2.
  EXPECT_NEAR(o.frequency, 0.08, 1e-16);
  EXPECT_EQ(o.point, fin.reference_point);  // the moment point unless given
  EXPECT_EQ(o.plunge_amplitude, 0.05);
  EXPECT_EQ(o.plunge_direction, (Vec3{0, 1, 0}));

  EXPECT_EQ(c.frame.follow_body, 0);
  EXPECT_EQ(c.frame.velocity, Vec3{});
  // Walls: the background's tagged by its key, the store's and fin's by their blocks; far fields in none.
  for (int b = 0; b < 3; ++b) {
    ASSERT_EQ(c.blocks[std::size_t(b)].boundaries.size(), 6u);
    EXPECT_EQ(c.blocks[std::size_t(b)].boundaries[0].body, b == 2 ? 1 : 0) << b;
    for (std::size_t r = 1; r < 6; ++r) EXPECT_EQ(c.blocks[std::size_t(b)].boundaries[r].body, -1) << b;
  }
}

TEST(BodyDeck, ConstantMotionAndAGivenFrameVelocity) {
  const std::string text = std::string(head) + box("background", 0, "farfield") +
                           box("store", 3, "tangent_wall") +
                           R"(
[[body]]
name = "store"
blocks = [2]
reference_point = [3.5, 0.5, 0.5]
[body.motion]
kind = "constant"
velocity = [0.1, 0, 0]
rate = 0.2
axis = [0, 0, -1]

[frame]
velocity = [0.3, 0, 0]
)" + unsteady;
  const coupling::FlowConfig c = parse_in_dir(text);
  const motion::ConstantRateMotion& m = std::get<motion::ConstantRateMotion>(c.bodies[0].motion);
  EXPECT_EQ(m.velocity, (Vec3{0.1, 0, 0}));
  EXPECT_EQ(m.omega, (Vec3{0, 0, -0.2}));
  EXPECT_EQ(m.point, (Vec3{3.5, 0.5, 0.5}));
  EXPECT_EQ(c.frame.velocity, (Vec3{0.3, 0, 0}));
  EXPECT_EQ(c.frame.follow_body, -1);
  EXPECT_EQ(c.blocks[1].boundaries[0].body, 0);
  EXPECT_TRUE(bodies_move(c));
}

// No [[body]]: nothing changes for today's decks (every region in no body's loads).
TEST(BodyDeck, ADeckWithoutBodiesHasNone) {
  const coupling::FlowConfig c =
      parse_in_dir(std::string(head) + box("background", 0, "tangent_wall") + "[time]\nsteps = 2\n");
  EXPECT_TRUE(c.bodies.empty());
  EXPECT_EQ(c.frame.follow_body, -1);
  EXPECT_EQ(c.blocks[0].boundaries[0].body, -1);
  EXPECT_FALSE(bodies_move(c));
}

// Still air is a valid free stream once a body moves through it.
TEST(BodyDeck, StillAirWithAMovingBody) {
  std::string text =
      std::string(head) + box("background", 0, "farfield") + box("store", 3, "tangent_wall") +
      "[[body]]\nname = \"s\"\nblocks = [2]\n[body.motion]\nkind = \"constant\"\nvelocity = [-0.5, 0, "
      "0]\n" +
      unsteady;
  text.replace(text.find("mach = 0.8"), 10, "mach = 0.0");
  EXPECT_EQ(error_of(text), "");
}

TEST(BodyDeck, RunEndTimeSumsTheScheduledSteps) {
  coupling::FlowTimeConfig t;
  t.integrator = flow::Integrator::bdf2;
  t.steps = 10;
  t.controls.dt = 0.1;
  flow::ScheduleEntry a;
  a.at_step = 4;
  a.dt = 0.5;
  flow::ScheduleEntry b;  // no dt: does not cut the span
  b.at_step = 6;
  b.newton = 3;
  flow::ScheduleEntry c;  // after the last step: no effect
  c.at_step = 20;
  c.dt = 9.0;
  t.schedule = {a, b, c};
  EXPECT_NEAR(run_end_time(t), 3 * 0.1 + 7 * 0.5, 1e-15);
  t.integrator = flow::Integrator::steady;
  EXPECT_EQ(run_end_time(t), 0.0);
}

// The reader's scales turn the file's numbers into flow units (the deck sets them from its units); a
// quaternion printed with few digits is normalised, columns may come in any order.
TEST(PoseTableCsv, ScalesColumnOrderAndNormalisation) {
  const fs::path f = test_dir() / "scaled.csv";
  std::ofstream(f)
      << "qw, qx, qy, qz, time, z, y, x\n1, 0, 0, 0, 0, 0, 0, 0\n0.7071, 0, 0, 0.7071, 2, 3, 2, 1\n";
  PoseTableFormat fmt;
  fmt.time_scale = 0.5;
  fmt.length_scale = 10.0;
  const motion::PoseTable t = read_pose_table(f, fmt);
  EXPECT_EQ(t.time, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(t.position[1], (Vec3{10, 20, 30}));
  EXPECT_NEAR(norm(t.attitude[1]), 1.0, 1e-15);
  EXPECT_NEAR(t.attitude[1].z, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(motion::check_pose_table(t), "");
}

TEST(PoseTableCsv, ErrorsNameFileLineAndColumn) {
  const auto error = [](const std::string& text, PoseAttitudeForm form = PoseAttitudeForm::quaternion) {
    const fs::path f = test_dir() / "bad.csv";
    std::ofstream(f) << text;
    PoseTableFormat fmt;
    fmt.attitude = form;
    try {
      read_pose_table(f, fmt);
    } catch (const InputError& e) {
      return std::string(e.what()).substr(f.string().size());
    }
    return std::string();
  };
  EXPECT_EQ(error("time,x,y,z,qw,qx,qy\n"),
            ":1: missing column 'qz', expected the columns time, x, y, z, qw, qx, qy, qz (attitude = "
            "\"quaternion\")");
  EXPECT_EQ(error("time,x,y,z,qw,qx,qy,qz,w\n"),
            ":1: unknown column 'w', expected the columns time, x, y, z, qw, qx, qy, qz (attitude = "
            "\"quaternion\")");
  EXPECT_EQ(error("time,x,y,z,yaw,pitch,roll,x\n", PoseAttitudeForm::euler321),
            ":1: column 'x' appears twice");
  EXPECT_EQ(error("time,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n1,0,zero,0,1,0,0,0\n"),
            ":3: column 'y': found 'zero', expected a finite number");
  EXPECT_EQ(error("time,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n1,0,0,0,2,0,0,0\n"),
            ":3: qw, qx, qy, qz of norm 2, expected a unit quaternion (norm 1 within 1e-3, scalar first)");
  EXPECT_EQ(error("time,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n"),
            ": 1 data row after the header, expected at least 2 (a pose history)");
  EXPECT_EQ(error(""),
            ": the file is empty, expected a header line: time, x, y, z, qw, qx, qy, qz (attitude = "
            "\"quaternion\")");
}

// A dimensional deck's table: times in the file's time_unit, positions in its length_unit (else grid
// units), both made non-dimensional by the case's scales (t* = t a / L, x* = x / L). FlowUnits is given
// by hand here: L_ref = 2 m, a = 340 m/s, grid in metres.
TEST(BodyDeck, ADimensionalDecksTableIsConvertedByItsUnits) {
  std::ofstream(test_dir() / "dimensional.csv")
      << "time,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n20,1,2,0,1,0,0,0\n";
  const auto deck = Deck::parse(R"([[body]]
name = "store"
blocks = [1]
[body.motion]
kind = "table"
file = "dimensional.csv"
attitude = "quaternion"
time_unit = "ms"
length_unit = "ft"

[[body]]
name = "grid_units"
blocks = [2]
[body.motion]
kind = "table"
file = "dimensional.csv"
attitude = "quaternion"
time_unit = "ms"
)",
                                test_dir() / "dimensional.toml");
  FlowUnits units;
  units.scales.dimensional = true;
  units.scales.length = 2.0;
  units.scales.speed_of_sound = 340.0;
  coupling::FlowConfig cfg;
  cfg.blocks.resize(2);
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.steps = 10;
  cfg.time.controls.dt = 0.34;  // 3.4 = 20 ms in flow units: the table's end exactly
  parse_frame_and_bodies(deck->root(), units, {"a", "b"}, cfg);
  const auto& t = std::get<motion::PoseTable>(cfg.bodies[0].motion);
  EXPECT_NEAR(t.time[1], 0.020 * 340.0 / 2.0, 1e-14);
  EXPECT_NEAR(t.position[1].x, 0.3048 / 2.0, 1e-15);
  EXPECT_NEAR(t.position[1].y, 2 * 0.3048 / 2.0, 1e-15);
  const auto& g = std::get<motion::PoseTable>(cfg.bodies[1].motion);
  EXPECT_NEAR(g.position[1].x, 1.0 / 2.0, 1e-15);  // grid units (metres here) / L_ref

  // One step more and the table falls short, in the file's unit.
  cfg = coupling::FlowConfig{};
  cfg.blocks.resize(2);
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.steps = 11;
  cfg.time.controls.dt = 0.34;
  try {
    parse_frame_and_bodies(deck->root(), units, {"a", "b"}, cfg);
    ADD_FAILURE() << "a table shorter than the run was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("its times run from 0 ms to 20 ms, the run needs 0 to 22 ms (11 "
                                         "steps of [time], schedule included): the table misses t = 22 ms"),
              std::string::npos)
        << e.what();
  }
}
