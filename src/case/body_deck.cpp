#include "case/body_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "case/flow_block_checks.hpp"
#include "case/pose_table_csv.hpp"
#include "case/units.hpp"

namespace freeflight::deck {

namespace {

using coupling::FlowBodyConfig;

enum class PoseKind { fixed, constant, table, oscillation };
inline constexpr EnumName<PoseKind> pose_kind_names[] = {{PoseKind::fixed, "fixed"},
                                                         {PoseKind::constant, "constant"},
                                                         {PoseKind::table, "table"},
                                                         {PoseKind::oscillation, "oscillation"}};
constexpr std::span<const EnumName<PoseKind>> enum_names(PoseKind) { return pose_kind_names; }

// Grid speeds are Mach numbers: above the free stream's own limit is a unit slip (m/s written).
constexpr double max_grid_speed = 50.0;

Vec3 unit_axis(const Table& t, std::string_view key) {
  const Vec3 a = t.vec3(key, Dimension::none);
  t.expect(norm(a) > 0.0, key, "a non-zero axis vector");
  return normalized(a);
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += fmt::format("{}\"{}\"", s.empty() ? "" : ", ", n);
  return s;
}

// The blocks of a generated store a [[body]] may name together: "<store>" (all but the background),
// "<store>.body" (its body blocks) and "<store>.fins"; single blocks go by their own names
// ("<store>.fin1", "<store>.interface", "<store>.body_q1").
std::vector<int> store_group(const std::string& name, const std::vector<std::string>& block_names,
                             const coupling::FlowConfig& cfg) {
  std::vector<int> out;
  for (std::size_t k = 0; k < cfg.blocks.size() && k < block_names.size(); ++k) {
    const coupling::FlowBlockConfig& bc = cfg.blocks[k];
    if (bc.source != coupling::BlockSource::store || bc.store < 0 || bc.store >= int(cfg.stores.size()))
      continue;
    const std::string& store = cfg.stores[std::size_t(bc.store)].description.name;
    const std::string& block = block_names[k];
    if (block.size() <= store.size() + 1 || block.compare(0, store.size() + 1, store + ".") != 0) continue;
    const std::string part = block.substr(store.size() + 1);
    const bool in = name == store             ? part != "background"
                    : name == store + ".body" ? part.rfind("body", 0) == 0
                    : name == store + ".fins" ? part.rfind("fin", 0) == 0
                                              : false;
    if (in) out.push_back(int(k));
  }
  return out;
}

// The 0-based blocks a [[body]] entry names (by deck name or 1-based number, or a store's group).
std::vector<int> block_indices(const Table& b, const Table::NameOrNumber& n,
                               const std::vector<std::string>& block_names, const coupling::FlowConfig& cfg) {
  if (n.name.empty()) {
    if (n.number < 1 || n.number > std::int64_t(block_names.size()))
      b.fail("blocks", fmt::format("found {}, expected a block number 1 to {} (the deck's [[block]] tables)",
                                   n.number, block_names.size()));
    return {int(n.number - 1)};
  }
  const auto it = std::find(block_names.begin(), block_names.end(), n.name);
  if (it != block_names.end()) return {int(it - block_names.begin())};
  std::vector<int> group = store_group(n.name, block_names, cfg);
  if (group.empty()) {
    std::string stores;
    for (const coupling::StoreConfig& s : cfg.stores)
      stores += fmt::format(
          ", \"{0}\" (every block of store {0} but the background), \"{0}.body\", "
          "\"{0}.fins\"",
          s.description.name);
    b.fail("blocks", fmt::format("found \"{}\", expected one of the deck's blocks: {}{}", n.name,
                                 quoted_list(block_names), stores));
  }
  return group;
}

int body_named(const Table& t, std::string_view key, const std::vector<FlowBodyConfig>& bodies) {
  const std::string name = t.string(key);
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return int(i);
  std::vector<std::string> names;
  for (const FlowBodyConfig& b : bodies) names.push_back(b.name);
  t.fail(key, bodies.empty()
                  ? fmt::format("found \"{}\", expected the name of a [[body]]: the deck has none", name)
                  : fmt::format("found \"{}\", expected one of the bodies: {}", name, quoted_list(names)));
}

// A unit name (such as "s", "ft") of dimension d: the SI value of one of it.
double unit_in_si(const Table& m, std::string_view key, Dimension d) {
  const std::string u = m.string(key);
  const std::optional<double> si = to_si(1.0, u, d);
  if (!si || !(*si > 0.0))
    m.fail(key, fmt::format("found \"{}\", expected a unit of {}: {}", u, dimension_name(d), unit_list(d)));
  return *si;
}

// How a table's times read in messages: flow time units per file unit, and the unit's name.
struct FileTime {
  double scale = 1.0;
  std::string unit;  // " ms"; empty: the deck's own (non-dimensional) time
};

// A table's file, its attitude form and its units; the times a run must cover are checked later.
motion::PoseTable read_table_motion(const Table& m, const FlowUnits& units, FileTime& file_time) {
  PoseTableFormat f;
  const std::filesystem::path file = m.file_path("file");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    m.fail("file",
           fmt::format("found {}, expected a pose table CSV (relative to the deck): there is no file {}",
                       m.raw("file"), file.string()));
  f.attitude = m.choice<PoseAttitudeForm>("attitude");
  if (f.attitude == PoseAttitudeForm::euler321) {
    if (!m.has("angle_unit"))
      m.fail("angle_unit",
             "attitude = \"euler321\" needs angle_unit = \"deg\" or \"rad\" (the unit of the file's "
             "yaw, pitch and roll)");
    f.angle_scale = unit_in_si(m, "angle_unit", Dimension::angle);
  } else if (m.has("angle_unit")) {
    m.fail("angle_unit", fmt::format("found {}, expected no angle_unit with attitude = \"quaternion\" (a "
                                     "quaternion has no unit)",
                                     m.raw("angle_unit")));
  }
  if (units.scales.dimensional) {
    if (!m.has("time_unit"))
      m.fail("time_unit", "a dimensional deck needs the unit of the file's times, such as time_unit = \"s\"");
    f.time_scale = units.time_from_si(unit_in_si(m, "time_unit", Dimension::time));
    file_time = {f.time_scale, fmt::format(" {}", m.string("time_unit"))};
    // Positions without a unit are in grid units, as every coordinate of the deck.
    f.length_scale = m.has("length_unit")
                         ? units.length_from_si(unit_in_si(m, "length_unit", Dimension::length))
                         : units.grid_scale();
  } else {
    for (const char* key : {"time_unit", "length_unit"})
      if (m.has(key))
        m.fail(key,
               fmt::format("found {}, expected no {} in a non-dimensional deck (the file's numbers are in "
                           "flow units, as the deck's)",
                           m.raw(key), key));
  }
  return read_pose_table(file, f);
}

motion::OscillationMotion read_oscillation(const Table& m, const FlowUnits& units, const FlowBodyConfig& body,
                                           double flight_speed) {
  motion::OscillationMotion o;
  o.point = units.point_or(m, "point", body.reference_point);
  o.axis = unit_axis(m, "axis");
  o.amplitude = m.quantity_or("amplitude", Dimension::angle, 0.0);
  o.mean_angle = m.quantity_or("mean_angle", Dimension::angle, 0.0);
  o.phase = m.quantity_or("phase", Dimension::angle, 0.0);
  o.plunge_amplitude = units.length_or(m, "plunge_amplitude", 0.0);
  o.plunge_phase = m.quantity_or("plunge_phase", Dimension::angle, 0.0);
  if (m.has("plunge_direction")) o.plunge_direction = unit_axis(m, "plunge_direction");
  if (o.amplitude == 0.0 && o.plunge_amplitude == 0.0)
    m.fail("amplitude", "an oscillation needs a pitch amplitude (\"1 deg\") or a plunge_amplitude, or both");
  if (m.has("frequency") == m.has("reduced_frequency"))
    m.fail(m.has("frequency") ? "reduced_frequency" : "frequency",
           "an oscillation needs one of frequency (\"2 Hz\", \"12 rad/s\") and reduced_frequency (k = omega "
           "L_ref / (2 V)), not both");
  if (m.has("frequency")) {
    o.frequency = units.frequency(m, "frequency");
    m.expect(o.frequency > 0.0, "frequency", "a positive frequency");
  } else {
    const double k = m.number("reduced_frequency");
    m.expect(k > 0.0, "reduced_frequency", "a positive reduced frequency k = omega L_ref / (2 V)");
    if (!(flight_speed > 0.0))
      m.fail("reduced_frequency",
             "a reduced frequency needs a free stream (mach > 0): give frequency instead");
    o.frequency = 2.0 * k * flight_speed / body.reference_length;
  }
  return o;
}

motion::ConstantRateMotion read_constant(const Table& m, const FlowUnits& units, const FlowBodyConfig& body) {
  motion::ConstantRateMotion c;
  c.velocity = units.velocity_or(m, "velocity", Vec3{});
  m.expect(norm(c.velocity) < max_grid_speed, "velocity",
           "a speed below Mach 50 (speeds are in free-stream speeds of sound, or give a unit)");
  const double rate = units.rate_or(m, "rate", 0.0);
  if (rate != 0.0) {
    c.omega = rate * unit_axis(m, "axis");
    c.point = units.point_or(m, "point", body.reference_point);
  }
  return c;
}

// A free-flight body's moment point: its CG, `cg` (grid units, as reference_point), by default the CG of
// the generated store whose blocks it holds. reference_point itself is refused: the CG is the moment point.
Vec3 free_flight_cg(const Table& b, const FlowUnits& units, const FlowBodyConfig& body,
                    const coupling::FlowConfig& cfg) {
  if (b.has("reference_point"))
    b.fail("reference_point",
           fmt::format("found {}, expected no reference_point in a free-flight deck: the moment point is the "
                       "body's CG (give cg, in grid units)",
                       b.raw("reference_point")));
  if (b.has("cg")) return units.point(b, "cg");
  for (const int k : body.blocks) {
    const coupling::FlowBlockConfig& bc = cfg.blocks[std::size_t(k)];
    if (bc.source == coupling::BlockSource::store && bc.store >= 0 && bc.store < int(cfg.stores.size()))
      return cfg.stores[std::size_t(bc.store)].description.cg * units.grid_scale();
  }
  b.fail("cg",
         "missing: a free-flight body needs its CG, cg = [x, y, z] in grid units (the default, a "
         "generated store's CG, needs a [[store]]'s blocks)");
}

[[noreturn]] void refuse_steady(const Table& t, std::string_view key, std::string_view found,
                                std::string_view what) {
  t.fail(key,
         fmt::format("found {}, expected {} in a steady run (integrator = \"steady\" would freeze the grid): "
                     "move with integrator = \"bdf2\" or \"backward_euler\"",
                     found, what));
}

}  // namespace

double run_end_time(const coupling::FlowTimeConfig& time) {
  if (time.integrator == flow::Integrator::steady) return 0.0;
  // Steps at one time step run between the schedule's dt changes: sum those spans.
  std::vector<long> starts{1};
  for (const flow::ScheduleEntry& e : time.schedule)
    if (e.dt && e.at_step > 1 && e.at_step <= time.steps) starts.push_back(e.at_step);
  starts.push_back(time.steps + 1);
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < starts.size(); ++i)
    t += double(starts[i + 1] - starts[i]) * flow::controls_at(time.controls, time.schedule, starts[i]).dt;
  return t;
}

bool bodies_move(const coupling::FlowConfig& cfg) {
  if (norm(cfg.frame.velocity) > 0.0) return true;
  return std::any_of(cfg.bodies.begin(), cfg.bodies.end(), [](const FlowBodyConfig& b) {
    return !std::holds_alternative<motion::FixedPose>(b.motion);
  });
}

std::vector<int> parse_frame_and_bodies(const Table& root, const FlowUnits& units,
                                        const std::vector<std::string>& block_names,
                                        coupling::FlowConfig& cfg, bool free_flight) {
  std::vector<int> body_table;  // what it returns
  const bool steady = cfg.time.integrator == flow::Integrator::steady;
  const std::vector<Table> block_tables = root.tables("block");
  std::vector<int> body_of_block(cfg.blocks.size(), -1);
  std::vector<Table> body_tables = root.tables("body");
  std::vector<std::optional<Table>> motion_tables;
  std::vector<FileTime> file_times;
  // A body's name, unique, and its blocks, each in one body at most (t: its [[body]] or component).
  const auto name_and_blocks = [&](const Table& t, FlowBodyConfig& body) {
    for (const FlowBodyConfig& other : cfg.bodies)
      if (other.name == body.name)
        t.fail("name", fmt::format("found \"{}\", expected a name no other body has (body '{}' at {})",
                                   body.name, other.name, other.origin));
    const int index = int(cfg.bodies.size());
    const std::vector<Table::NameOrNumber> blocks = t.name_or_number_list("blocks", "a block");
    if (blocks.empty())
      t.fail("blocks", "found [], expected the blocks that move with the body (at least one)");
    for (const Table::NameOrNumber& n : blocks)
      for (const int k : block_indices(t, n, block_names, cfg)) {
        if (const int other = body_of_block[std::size_t(k)]; other >= 0) {
          const bool here = other == index;  // named twice in this list
          t.fail("blocks",
                 fmt::format("block {} '{}' is already in body '{}' ({}), expected each block in one body "
                             "at most",
                             k + 1, block_names[std::size_t(k)],
                             here ? body.name : cfg.bodies[std::size_t(other)].name,
                             here ? body.origin : cfg.bodies[std::size_t(other)].origin));
        }
        body_of_block[std::size_t(k)] = index;
        body.blocks.push_back(k);
      }
  };
  for (std::size_t bt = 0; bt < body_tables.size(); ++bt) {
    const Table& b = body_tables[bt];
    FlowBodyConfig body;
    FileTime file_time;
    body.origin = file_line(b);
    body.name = b.file_name_part("name");
    name_and_blocks(b, body);
    if (free_flight) {
      body.reference_point = free_flight_cg(b, units, body, cfg);
    } else {
      body.reference_point = units.point_or(b, "reference_point", Vec3{});
    }
    body.reference_area = units.area_or(b, "reference_area", 1.0);
    b.expect(body.reference_area > 0.0, "reference_area", "a positive reference area");
    body.reference_length = units.length_or(b, "reference_length", 1.0);
    b.expect(body.reference_length > 0.0, "reference_length", "a positive reference length");

    const std::optional<Table> m = b.optional_table("motion");
    if (m && free_flight)
      throw InputError(fmt::format(
          "{}: {}: found a [body.motion] table, expected none in a free-flight deck: the 6-DOF moves "
          "the body (give its mass, inertia, cg and release state as keys of [[body]])",
          m->where(), b.path("motion")));
    if (m) {
      switch (m->choice<PoseKind>("kind")) {
        case PoseKind::fixed:
          break;
        case PoseKind::constant:
          body.motion = read_constant(*m, units, body);
          break;
        case PoseKind::table:
          body.motion = read_table_motion(*m, units, file_time);
          break;
        case PoseKind::oscillation:
          body.motion = read_oscillation(*m, units, body, cfg.freestream.mach);
          break;
      }
      if (steady && !std::holds_alternative<motion::FixedPose>(body.motion))
        refuse_steady(*m, "kind", m->raw("kind"), "kind = \"fixed\"");
    }
    const FlowBodyConfig main = body;
    cfg.bodies.push_back(std::move(body));
    body_table.push_back(int(bt));
    motion_tables.push_back(m);
    file_times.push_back(file_time);
    if (!free_flight) continue;
    // A hinged component with grids: a body of its own, "<body>.<component>", whose moment point is the
    // component's CG.
    for (const Table& c : b.tables("component")) {
      if (!c.has("blocks")) continue;
      FlowBodyConfig cb;
      cb.origin = file_line(c);
      cb.name = main.name + "." + c.string("name");
      name_and_blocks(c, cb);
      cb.reference_point = units.point(c, "cg");
      cb.reference_area = units.area_or(c, "reference_area", main.reference_area);
      c.expect(cb.reference_area > 0.0, "reference_area", "a positive reference area");
      cb.reference_length = units.length_or(c, "reference_length", main.reference_length);
      c.expect(cb.reference_length > 0.0, "reference_length", "a positive reference length");
      cfg.bodies.push_back(std::move(cb));
      body_table.push_back(int(bt));
      motion_tables.push_back(std::nullopt);
      file_times.push_back({});
    }
  }

  // A block moves with its body or by its own [block.motion], never both.
  for (std::size_t k = 0; k < cfg.blocks.size() && k < block_tables.size(); ++k) {
    const int body = body_of_block[k];
    if (body < 0) continue;
    if (const std::optional<Table> bm = block_tables[k].optional_table("motion"))
      throw InputError(
          fmt::format("{}: block[{}].motion: block {} '{}' moves with body '{}' ({}): give the "
                      "motion in [body.motion], not [block.motion]",
                      bm->where(), k + 1, k + 1, block_names[k], cfg.bodies[std::size_t(body)].name,
                      cfg.bodies[std::size_t(body)].origin));
  }

  // With bodies or a frame, every grid moves through them: a block's own [block.motion] would be
  // overridden (a block in no body is fixed in C and moves at V_C), so it is refused.
  if (!cfg.bodies.empty() || root.optional_table("frame")) {
    for (std::size_t k = 0; k < cfg.blocks.size() && k < block_tables.size(); ++k)
      if (const std::optional<Table> bm = block_tables[k].optional_table("motion"))
        throw InputError(fmt::format(
            "{}: block[{}].motion: block {} '{}' has its own motion in a deck with {}: give a grid speed "
            "as [frame] velocity and a moving block as a [[body]] with its [body.motion]",
            bm->where(), k + 1, k + 1, block_names[k], cfg.bodies.empty() ? "[frame]" : "[[body]]"));
  }

  // Which body each region's loads count in: its `body` key (walls only), else its block's body for walls.
  // (A generated store's blocks come after the [[block]] tables and have no [[block.boundary]].)
  for (std::size_t k = 0; k < cfg.blocks.size(); ++k) {
    std::vector<flow::BoundaryRegion>& regions = cfg.blocks[k].boundaries;
    const std::vector<Table> deck_regions =
        k < block_tables.size() ? block_tables[k].tables("boundary") : std::vector<Table>{};
    for (std::size_t r = 0; r < regions.size(); ++r) {
      flow::BoundaryRegion& region = regions[r];
      const bool wall = region.kind == flow::BcKind::tangent_wall;
      region.body = wall ? body_of_block[k] : -1;
      if (r >= deck_regions.size() || !deck_regions[r].has("body")) continue;
      const Table& t = deck_regions[r];
      if (!wall)
        t.fail("body",
               fmt::format("found {} on a {} region, expected a body only on tangent_wall regions (loads "
                           "are integrated over walls)",
                           t.raw("body"), name_of(region.kind)));
      region.body = body_named(t, "body", cfg.bodies);
    }
  }

  const std::optional<Table> frame = root.optional_table("frame");
  if (frame && free_flight)
    throw InputError(
        fmt::format("{}: frame: found a [frame] table, expected none in a free-flight deck: "
                    "[free_flight] mode sets frame C (pinned: it follows the first body's CG, "
                    "translating: at rest)",
                    frame->where()));
  if (const std::optional<Table>& f = frame) {
    if (f->has("velocity") && f->has("follow"))
      f->fail("follow",
              fmt::format("found {} and a velocity, expected one of them: V_C is given (velocity) or "
                          "follows a body (follow), not both",
                          f->raw("follow")));
    cfg.frame.velocity = units.velocity_or(*f, "velocity", Vec3{});
    f->expect(norm(cfg.frame.velocity) < max_grid_speed, "velocity",
              "a speed below Mach 50 (speeds are in free-stream speeds of sound, or give a unit)");
    // A constant V_C moves no vertex: a steady run solves the flow that is steady in C (the legacy
    // [block.motion] velocity of the ramp frames is the same thing).
    if (f->has("follow")) cfg.frame.follow_body = body_named(*f, "follow", cfg.bodies);
  }

  // A table must hold every time the run will ask for: 0 to the last step's end.
  const double t_end = run_end_time(cfg.time);
  for (std::size_t i = 0; i < cfg.bodies.size(); ++i) {
    const motion::PoseTable* table = std::get_if<motion::PoseTable>(&cfg.bodies[i].motion);
    if (!table || steady) continue;
    const motion::TimeRange range = motion::time_range(cfg.bodies[i].motion);
    // The evaluator decides (it allows the round-off of a summed time).
    for (const double t : {0.0, t_end}) {
      try {
        motion::evaluate(cfg.bodies[i].motion, t);
      } catch (const std::domain_error&) {
        const Table& m = *motion_tables[i];
        const FileTime& u = file_times[i];
        m.fail(
            "file",
            fmt::format("found {}: its times run from {:.6g}{} to {:.6g}{}, the run needs 0 to {:.6g}{} ({} "
                        "steps of [time], schedule included): the table misses t = {:.6g}{}, expected a "
                        "table that covers the whole run",
                        m.raw("file"), range.first / u.scale, u.unit, range.last / u.scale, u.unit,
                        t_end / u.scale, u.unit, cfg.time.steps, t / u.scale, u.unit));
      }
    }
  }
  return body_table;
}

}  // namespace freeflight::deck
