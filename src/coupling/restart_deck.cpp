#include "coupling/restart_deck.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/checksum.hpp"
#include "flow/boundary.hpp"
#include "motion/pose_source.hpp"

namespace freeflight::coupling {

namespace {

class Entries {
 public:
  void add(std::string key, std::string value, EntryRole role = EntryRole::physics, std::int64_t from = 0) {
    m_e.push_back({std::move(key), std::move(value), role, from});
  }
  void add(std::string key, double v, EntryRole role = EntryRole::physics, std::int64_t from = 0) {
    add(std::move(key), entry_value(v), role, from);
  }
  void add(const std::string& key, const Vec3& v, EntryRole role = EntryRole::physics) {
    add(key, fmt::format("({}, {}, {})", v.x, v.y, v.z), role);
  }
  std::vector<DeckEntry> take() { return std::move(m_e); }

 private:
  std::vector<DeckEntry> m_e;
};

std::string hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

// The FNV-1a hash of a file's bytes ("unreadable" when it cannot be read: then it differs from any hash).
std::string file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "unreadable";
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Fnv1a64 h;
  h.add(bytes.data(), bytes.size());
  return hex(h.value());
}

void push(std::vector<double>& v, const Vec3& x) { v.insert(v.end(), {x.x, x.y, x.z}); }
void push(std::vector<double>& v, const Mat3& m) {
  for (const auto& row : m.a) v.insert(v.end(), {row[0], row[1], row[2]});
}

}  // namespace

std::uint64_t grid_hash(const grid::StructuredBlock& g) {
  std::vector<double> v;
  const std::array<int, 3> n = g.vertex_counts();
  v.reserve(std::size_t(n[0]) * n[1] * n[2] * 3 + 3);
  v.insert(v.end(), {double(n[0]), double(n[1]), double(n[2])});
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) push(v, g.vertex(i, j, k));
  return hash_doubles(v);
}

namespace {

// A pose source as one deck entry: its kind and every number that shapes the motion (a table by its size
// and a hash of its rows, so a changed file is caught without listing it).
std::string describe_motion(const motion::PoseSource& source) {
  auto v3 = [](const Vec3& v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); };
  if (std::holds_alternative<motion::FixedPose>(source)) return "fixed";
  if (const auto* c = std::get_if<motion::ConstantRateMotion>(&source))
    return fmt::format("constant velocity {} omega {} point {}", v3(c->velocity), v3(c->omega), v3(c->point));
  if (const auto* o = std::get_if<motion::OscillationMotion>(&source))
    return fmt::format(
        "oscillation point {} axis {} mean {} amplitude {} frequency {} phase {} plunge {} along {} phase {}",
        v3(o->point), v3(o->axis), o->mean_angle, o->amplitude, o->frequency, o->phase, o->plunge_amplitude,
        v3(o->plunge_direction), o->plunge_phase);
  const auto& t = std::get<motion::PoseTable>(source);
  std::vector<double> all;
  for (std::size_t n = 0; n < t.time.size(); ++n) {
    const Vec3& x = t.position[n];
    const Quat& q = t.attitude[n];
    all.insert(all.end(), {t.time[n], x.x, x.y, x.z, q.w, q.x, q.y, q.z});
  }
  Fnv1a64 h;
  h.add(all.data(), all.size() * sizeof(double));
  return fmt::format("table of {} rows, hash {:016x}", t.time.size(), h.value());
}

}  // namespace

std::vector<DeckEntry> flow_deck_entries(const FlowConfig& cfg,
                                         const std::vector<std::uint64_t>& grid_hashes) {
  Entries e;
  using R = EntryRole;
  e.add("freestream.mach", cfg.freestream.mach);
  e.add("freestream.alpha (rad)", cfg.freestream.alpha);
  e.add("freestream.beta (rad)", cfg.freestream.beta);
  e.add("freestream.gamma", cfg.freestream.gamma);
  e.add("numerics.scheme", std::to_string(int(cfg.numerics.scheme)));
  e.add("numerics.limiter", std::to_string(int(cfg.numerics.limiter)));
  e.add("numerics.entropy_fix", cfg.numerics.flux.entropy_fix);
  // Only when off (the default is on): checkpoints written before the key existed restart as they are.
  if (!cfg.numerics.flux.positivity_fallback) e.add("numerics.positivity_fallback", "false");
  e.add("numerics.smoother", std::string(name_of(cfg.numerics.smoother)));
  // Only when off (the default is on): checkpoints written before the key existed restart as they are.
  if (!cfg.numerics.two_dimensional) e.add("numerics.two_dimensional", "false");
  // The pieces are what a checkpoint holds, block by block.
  e.add("partition.max_piece_cells", double(cfg.connectivity.max_piece_cells));
  e.add("connectivity.automatic", cfg.connectivity.automatic ? "true" : "false");
  e.add("connectivity.tolerance", cfg.connectivity.tolerance);
  for (std::size_t n = 0; n < cfg.connectivity.interfaces.size(); ++n) {
    const InterfaceConfig& f = cfg.connectivity.interfaces[n];
    e.add(fmt::format("interface {}", n + 1),
          fmt::format("block {} {} [{},{},{}]-[{},{},{}] to block {} {} [{},{},{}]-[{},{},{}]{}",
                      f.block_a + 1, flow::to_string(f.side_a), f.cells_a.lo[0], f.cells_a.lo[1],
                      f.cells_a.lo[2], f.cells_a.hi[0], f.cells_a.hi[1], f.cells_a.hi[2], f.block_b + 1,
                      flow::to_string(f.side_b), f.cells_b.lo[0], f.cells_b.lo[1], f.cells_b.lo[2],
                      f.cells_b.hi[0], f.cells_b.hi[1], f.cells_b.hi[2],
                      f.transform ? fmt::format(" transform [{}, {}, {}]", (*f.transform)[0],
                                                (*f.transform)[1], (*f.transform)[2])
                                  : std::string()));
  }
  e.add("time.integrator", std::to_string(int(cfg.time.integrator)));
  // The base controls act from step 1 on; a schedule entry from its step on.
  const flow::StepControls& c = cfg.time.controls;
  e.add("time.dt", c.dt, R::schedule, 1);
  e.add("time.cfl", c.cfl, R::schedule, 1);
  e.add("time.newton_iterations", double(c.newton), R::schedule, 1);
  e.add("time.inner_iterations", double(c.inner), R::schedule, 1);
  e.add("time.inner_tolerance", c.inner_tolerance, R::schedule, 1);
  if (c.pseudo_cfl > 0.0) e.add("time.pseudo_cfl", c.pseudo_cfl, R::schedule, 1);
  // Only when on: checkpoints written before the key existed restart under decks without it. A schedule
  // entry may turn it on (or change it) from a step after the checkpoint's.
  if (c.update_limit > 0.0) e.add("numerics.update_limit", c.update_limit, R::schedule, 1);
  // Only when on (as update_limit): the rebuild schedule decides the iterates, so a restart continues it.
  if (c.reuse.reuses()) {
    e.add("numerics.operator_rebuild_every", double(c.reuse.rebuild_every));
    e.add("numerics.operator_rebuild_on_stall", c.reuse.rebuild_on_stall);
  }
  for (const flow::ScheduleEntry& s : cfg.time.schedule) {
    const std::string k = fmt::format("time.schedule(at_step {})", s.at_step);
    if (s.dt) e.add(k + ".dt", *s.dt, R::schedule, s.at_step);
    if (s.cfl) e.add(k + ".cfl", *s.cfl, R::schedule, s.at_step);
    if (s.pseudo_cfl) e.add(k + ".pseudo_cfl", *s.pseudo_cfl, R::schedule, s.at_step);
    if (s.update_limit) e.add(k + ".update_limit", *s.update_limit, R::schedule, s.at_step);
    if (s.newton) e.add(k + ".newton_iterations", double(*s.newton), R::schedule, s.at_step);
    if (s.inner) e.add(k + ".inner_iterations", double(*s.inner), R::schedule, s.at_step);
    if (s.inner_tolerance) e.add(k + ".inner_tolerance", *s.inner_tolerance, R::schedule, s.at_step);
  }
  e.add("time.steps", double(cfg.time.steps), R::stop);
  e.add("time.residual_orders", cfg.time.residual_orders, R::stop);
  e.add("blocks", double(cfg.blocks.size()));
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    const FlowBlockConfig& bc = cfg.blocks[b];
    const std::string k = fmt::format("block {}", b + 1);
    if (b < grid_hashes.size()) e.add(k + ".grid (hash of its vertices)", hex(grid_hashes[b]));
    std::string bcs;
    for (const flow::BoundaryRegion& r : bc.boundaries)
      bcs += fmt::format("{}{} {} [{},{},{}]-[{},{},{}]", bcs.empty() ? "" : "; ", flow::to_string(r.kind),
                         flow::to_string(r.side), r.cells.lo[0], r.cells.lo[1], r.cells.lo[2], r.cells.hi[0],
                         r.cells.hi[1], r.cells.hi[2]);
    e.add(k + ".boundaries", bcs);
    std::string bodies;
    for (const flow::BoundaryRegion& r : bc.boundaries)
      bodies += fmt::format("{}{}", bodies.empty() ? "" : ", ", r.body);
    e.add(k + ".region_bodies", "[" + bodies + "]");
    e.add(k + ".grid_speed", bc.motion.velocity);
    e.add(k + ".rotation", bc.motion.omega);
    e.add(k + ".rotation_point", bc.motion.point);
  }
  // The scales turn the same non-dimensional run into other seconds and newtons: the histories a restart
  // appends to would change their meaning, so they stay (like the telemetry units of a trajectory).
  e.add("scales.dimensional", cfg.scales.dimensional ? "true" : "false");
  e.add("scales.length (m)", cfg.scales.length);
  e.add("scales.density (kg/m^3)", cfg.scales.density);
  e.add("scales.speed_of_sound (m/s)", cfg.scales.speed_of_sound);
  e.add("grid_scale", cfg.grid_scale);
  e.add("output.load_units", cfg.load_units == LoadUnits::si ? "si" : "imperial");
  e.add("frame.velocity", cfg.frame.velocity);
  e.add("frame.follow", double(cfg.frame.follow_body));
  e.add("bodies", double(cfg.bodies.size()));
  for (std::size_t b = 0; b < cfg.bodies.size(); ++b) {
    const FlowBodyConfig& body = cfg.bodies[b];
    const std::string k = fmt::format("body {}", b + 1);
    e.add(k + ".name", body.name);
    std::string blocks;
    for (const int blk : body.blocks) blocks += fmt::format("{}{}", blocks.empty() ? "" : ", ", blk + 1);
    e.add(k + ".blocks", "[" + blocks + "]");
    e.add(k + ".reference_point", body.reference_point);
    e.add(k + ".reference_area", body.reference_area);
    e.add(k + ".reference_length", body.reference_length);
    e.add(k + ".motion", describe_motion(body.motion));
  }
  // Entries only in an overset deck: the checkpoints of other decks keep their entries, and restart.
  if (const OversetConfig& ov = cfg.overset; ov.enabled) {
    e.add("overset.fringe_layers", double(ov.assembly.fringe_layers));
    e.add("overset.minimise_overlap", ov.assembly.minimise_overlap ? "true" : "false");
    e.add("overset.cap_open_surfaces", ov.cap_open_surfaces ? "true" : "false");
    e.add("overset.on_surface_tolerance", ov.assembly.on_surface_tolerance);
    // A limit that stops the run, as the stop conditions: a restart may raise it past a stop.
    e.add("overset.max_orphans", double(ov.max_orphans), R::stop);
    std::string priority;
    for (const int p : ov.priority) priority += fmt::format("{}{}", priority.empty() ? "" : ", ", p);
    e.add("overset.priority", "[" + priority + "]");
    e.add("overset.closing_surfaces", double(ov.closing_surfaces.size()));
    for (std::size_t n = 0; n < ov.closing_surfaces.size(); ++n) {
      const ClosingSurfaceConfig& cs = ov.closing_surfaces[n];
      // By its file's name and contents: a moved deck folder restarts, a changed surface does not.
      e.add(fmt::format("overset.closing_surface {}", n + 1),
            fmt::format("block {} file {} hash {}", cs.block + 1, cs.file.filename().string(),
                        file_hash(cs.file)));
    }
    for (std::size_t b = 0; b < ov.body_group.size() && b < cfg.bodies.size(); ++b) {
      const int g = ov.body_group[b];
      e.add(fmt::format("body {}.group", b + 1),
            g >= 0 && std::size_t(g) < ov.group_names.size() ? ov.group_names[std::size_t(g)] : "(none)");
    }
  }
  const FlowOutputConfig& o = cfg.output;
  e.add("output.stem", o.stem, R::output);
  std::string at;
  for (long s : o.at_steps) at += fmt::format("{}{}", at.empty() ? "" : ", ", s);
  e.add("output.at_steps", "[" + at + "]", R::output);
  e.add("output.every", double(o.every), R::output);
  e.add("output.vtk", o.vtk ? "true" : "false", R::output);
  e.add("output.plot3d", o.plot3d ? "true" : "false", R::output);
  e.add("output.cgns", o.cgns ? "true" : "false", R::output);
  e.add("output.checkpoint_every", double(o.checkpoint_every), R::output);
  e.add("output.checkpoint_minutes", o.checkpoint_minutes, R::output);
  e.add("output.probes", double(o.probes.size()), R::output);
  return e.take();
}

std::vector<DeckEntry> trajectory_deck_entries(const TrajectoryConfig& cfg) {
  Entries e;
  using R = EntryRole;
  e.add("trajectory.dt (s)", cfg.dt);
  e.add("trajectory.end_time (s)", cfg.end_time, R::stop);
  e.add("trajectory.stop_at_ground", cfg.stop_at_ground ? "true" : "false", R::stop);
  e.add("trajectory.stop_below_mach", cfg.stop_below_mach, R::stop);
  e.add("trajectory.checkpoint_every", double(cfg.checkpoint_every), R::output);
  e.add("trajectory.checkpoint_minutes", cfg.checkpoint_minutes, R::output);
  // The telemetry columns change with the units: a restart appends to the same file, so they stay.
  e.add("telemetry.units", cfg.units == TelemetryUnits::si ? "si" : "imperial");
  e.add("telemetry.every", double(cfg.telemetry_every), R::output);
  e.add("atmosphere.model", std::to_string(int(cfg.atmosphere.model)));
  e.add("atmosphere.release_altitude (m)", cfg.atmosphere.release_altitude);
  e.add("gravity.model", std::to_string(int(cfg.gravity.model)));
  e.add("gravity.g0 (m/s^2)", cfg.gravity.g0);
  e.add("gravity.mu (m^3/s^2)", cfg.gravity.mu);
  e.add("gravity.planet_radius (m)", cfg.gravity.planet_radius);
  e.add("freestream.air_velocity (m/s)", cfg.air_velocity);
  e.add("bodies", double(cfg.bodies.size()));
  for (const TrajectoryBody& b : cfg.bodies) {
    const std::string k = fmt::format("body \"{}\"", b.body.name);
    e.add(k + ".mass (kg)", b.body.main.mass);
    std::vector<double> inertia;
    push(inertia, b.body.main.inertia);
    e.add(k + ".inertia (kg m^2)", fmt::format("{}", fmt::join(inertia, ", ")));
    e.add(k + ".cg (m)", b.body.cg);
    e.add(k + ".origin (m)", b.origin);
    e.add(k + ".attitude",
          fmt::format("({}, {}, {}, {})", b.attitude.w, b.attitude.x, b.attitude.y, b.attitude.z));
    e.add(k + ".velocity (m/s)", b.velocity);
    e.add(k + ".omega (rad/s)", b.omega);
    e.add(k + ".release_time (s)", b.release_time);
    e.add(k + ".loads", std::to_string(int(b.loads)) + "/" + std::to_string(int(b.aero_update)));
    for (const motion::HingedComponent& h : b.body.components) {
      std::vector<double> v = {h.mass.mass,
                               h.initial_angle,
                               double(int(h.mode)),
                               h.free.spring_stiffness,
                               h.free.spring_rest_angle,
                               h.free.damping,
                               double(h.free.has_stops),
                               h.free.min_angle,
                               h.free.max_angle,
                               h.free.stop_stiffness,
                               h.free.stop_damping};
      push(v, h.mass.inertia);
      push(v, h.cg);
      push(v, h.mount.R);
      push(v, h.mount.t);
      push(v, h.hinge_point);
      push(v, h.hinge_axis);
      for (const motion::MotionCycle& m : h.cycles)
        v.insert(v.end(),
                 {m.motion_begins, m.acceleration_ends, m.deceleration_begins, m.motion_ends, m.max_rate});
      e.add(fmt::format("{}.component \"{}\" (hash)", k, h.name), hex(hash_doubles(v)));
    }
    for (const motion::Ejector& j : b.ejectors) {
      std::vector<double> v = {double(int(j.table)), j.stroke_length, j.end_time};
      push(v, j.point);
      push(v, j.direction);
      v.insert(v.end(), j.abscissa.begin(), j.abscissa.end());
      v.insert(v.end(), j.force.begin(), j.force.end());
      e.add(fmt::format("{}.ejector \"{}\" (hash)", k, j.name), hex(hash_doubles(v)));
    }
    if (b.loads == LoadSource::aero_table) {
      const motion::AeroTable& t = b.aero_table;
      std::vector<double> v(t.mach);
      v.insert(v.end(), t.alpha_total.begin(), t.alpha_total.end());
      for (const motion::AeroCoefficients& c : t.coefficients)
        v.insert(v.end(), {c.CA, c.CN, c.CY, c.Cl, c.Cm, c.Cn});
      v.insert(v.end(), t.damping_mach.begin(), t.damping_mach.end());
      for (const motion::AeroDamping& d : t.damping) v.insert(v.end(), {d.Clp, d.Cmq, d.Cnr});
      e.add(k + ".aero_table (hash)", hex(hash_doubles(v)));
      e.add(k + ".aero_reference (m^2, m)",
            fmt::format("{}, {}, ({}, {}, {})", b.aero_reference.area, b.aero_reference.length,
                        b.aero_reference.moment_reference_body.x, b.aero_reference.moment_reference_body.y,
                        b.aero_reference.moment_reference_body.z));
    }
  }
  return e.take();
}

}  // namespace freeflight::coupling
