#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <tuple>
#include <utility>

#include "core/error.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"
#include "core/log.hpp"
#include "coupling/body_loads.hpp"
#include "coupling/free_flight.hpp"
#include "coupling/restart_deck.hpp"
#include "coupling/store_motion.hpp"
#include "flow/gas.hpp"
#include "io/csv_cut_back.hpp"
#include "io/csv_table.hpp"
#include "motion/telemetry_frame.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {

namespace {

using clock = std::chrono::steady_clock;
using motion::ExternalLoads;
using motion::Loads;
using motion::MultibodyState;

// Roll about x, pitch about z, yaw about y of the CFD axes: R = Ry(psi) Rz(theta) Rx(phi), the 3-2-1
// sequence with y the vertical (motion_history_file).
Vec3 cfd_euler(const Mat3& r) {
  const double theta = std::asin(std::clamp(r(1, 0), -1.0, 1.0));
  return {std::atan2(-r(1, 2), r(1, 1)), theta, std::atan2(-r(2, 0), r(0, 0))};
}

struct UnitNames {
  double length, velocity, force, moment, density, pressure;
  const char *l, *v, *f, *m, *rho, *p;
};
UnitNames unit_names(TelemetryUnits u) {
  if (u == TelemetryUnits::imperial)
    return {1.0 / constants::foot,
            1.0 / constants::foot,
            1.0 / constants::pound_force,
            1.0 / (constants::pound_force * constants::foot),
            constants::foot * constants::foot * constants::foot / constants::slug,
            constants::foot * constants::foot / constants::pound_force,
            "ft",
            "ft_s",
            "lbf",
            "ft_lbf",
            "slug_ft3",
            "lbf_ft2"};
  return {1.0, 1.0, 1.0, 1.0, 1.0, 1.0, "m", "m_s", "N", "N_m", "kg_m3", "Pa"};
}

std::vector<std::string> motion_columns(TelemetryUnits units, const std::vector<std::string>& hinges) {
  const UnitNames u = unit_names(units);
  std::vector<std::string> c = {"step", "time_s", "flight_time_s"};
  for (const char* a : {"x", "y", "z"}) c.push_back(fmt::format("{}_{}", a, u.l));
  for (const char* a : {"vx", "vy", "vz"}) c.push_back(fmt::format("{}_{}", a, u.v));
  for (const char* a : {"phi_deg", "theta_deg", "psi_deg", "p_deg_s", "q_deg_s", "r_deg_s"}) c.push_back(a);
  for (const char* a : {"XC", "YC", "ZC"}) c.push_back(fmt::format("{}_{}", a, u.l));
  for (const char* a : {"VCx", "VCy", "VCz"}) c.push_back(fmt::format("{}_{}", a, u.v));
  for (const char* a : {"Fx", "Fy", "Fz"}) c.push_back(fmt::format("{}_{}", a, u.f));
  for (const char* a : {"Mx", "My", "Mz"}) c.push_back(fmt::format("{}_{}", a, u.m));
  c.push_back("mach");
  c.push_back(fmt::format("altitude_{}", u.l));
  c.push_back("phase");
  // The far field the flow had this step: the release air, or (us1976) the air at the first store's altitude.
  c.push_back(fmt::format("rho_inf_{}", u.rho));
  c.push_back(fmt::format("p_inf_{}", u.p));
  for (const std::string& h : hinges) {
    c.push_back(fmt::format("hinge_{}_deg", h));
    c.push_back(fmt::format("hinge_{}_rate_deg_s", h));
    c.push_back(fmt::format("hinge_{}_moment_{}", h, u.m));
  }
  return c;
}

// The phases of a store in the motion history.
enum class FlightPhase { captive = 0, held = 1, free = 2 };

// Everything one store needs during the run.
struct StoreRun {
  const FreeFlightStore* cfg = nullptr;
  std::unique_ptr<StoreMotion> motion;
  motion::TelemetryFrame telemetry;
  TelemetryWriter writer;
  io::CsvTable history;
  std::vector<std::string> hinge_names, ejector_names;
  // The flow's loads of the last good step (SI, inertial axes, about each CG), frozen over the next.
  ExternalLoads frozen;
  std::vector<Vec3> hinge_moment;  // per component: the flow's moment about its hinge point, I axes, N m
  double mach = 0.0, altitude = 0.0;
};

// A store's state at a step's start, for undo.
struct SavedStore {
  bool released;
  MultibodyState state;
  std::vector<motion::EjectorState> ejectors;
};

class FreeFlightRunner {
 public:
  FreeFlightRunner(const FreeFlightConfig& cfg, const RunContext& ctx);
  FreeFlightResult run();
  const FlowMotionHooks& hooks() const { return m_hooks; }
  const FlowConfig& flow() const { return m_flow; }

 private:
  // Flow time <-> flight time (s).
  double flight_time(double t) const { return (t - m_captive_end) * m_time_unit; }
  FrameState frame_now() const;
  void set_loads(const std::vector<flow::WallLoads>& loads);
  FrameState advance(double t0, double t1, bool keep_start);
  FrameState sub_iterate(int m, const std::vector<flow::WallLoads>& loads);
  void undo();
  Vec5 freestream(double t) const;
  motion::AtmosphereState air_at(const StoreRun& s) const;
  // The store's altitude and Mach number (relative to the air) at its current state, for the histories.
  void update_air_data(StoreRun& s) const;
  // Frame C's X_C and V_C (non-dimensional) for the stores' states: the first store's CG displacement and
  // velocity in the pinned mode, at rest in the translating one.
  std::pair<Vec3, Vec3> frame_offset_velocity() const;
  StepEnd record(long step, double t1, const std::vector<flow::WallLoads>& loads);
  bool captive_converged(std::string& report) const;
  void end_captive(double t);
  void open_histories(const RunContext& ctx, bool restart, long step);
  void open_telemetry(StoreRun& s, bool resume);
  void write_telemetry(StoreRun& s, double tau);
  void write_history(StoreRun& s, long step, double t);
  std::vector<double> save() const;
  void restore(const std::vector<double>& v);
  std::string progress_note() const;
  double altitude_of(const StoreRun& s) const {
    return s.motion->integrator().gravity().altitude(s.motion->state().main.position);
  }

  const FreeFlightConfig& m_cfg;
  const RunContext& m_ctx;
  FlowConfig m_flow;
  // The far field the flow solves with, as last handed to it: the release free stream, or (us1976) the
  // air at the first store's altitude at the step's poses.
  Vec5 m_far_field;
  FlowMotionHooks m_hooks;
  const ReferenceScales m_scales;
  const double m_time_unit;  // s per flow time unit
  std::vector<StoreRun> m_stores;
  // Per flow body: its store and component (-1: the main body), or store -1 (a body no store moves).
  std::vector<std::pair<int, int>> m_body_of;
  bool m_captive = false;
  double m_captive_end = 0.0;  // flow time the captive phase ended (0 without one)
  long m_captive_steps = 0;
  bool m_captive_failed = false;
  std::string m_captive_report;
  std::deque<std::vector<double>> m_window;  // per step: every store's main-body loads in body axes, SI
  long m_flight_steps = 0;                   // steps since the captive phase ended
  std::vector<flow::WallLoads> m_step_start_loads;  // the flow's loads the step started from (sub-iteration)
  // The step in hand.
  std::vector<SavedStore> m_saved;
  double m_t0 = 0.0, m_t1 = 0.0;
  std::string m_stop_reason;
  bool m_stop = false;
  double m_coupling_seconds = 0.0;
  // Translating mode: the stores whose CG's sphere must stay in their background's core (SI), and whether
  // the run has said that it left it.
  struct CoreWatch {
    int store = -1;
    BackgroundCore core;
    bool warned = false;
  };
  std::vector<CoreWatch> m_core_watch;
  void watch_cores(double t1);
};

FreeFlightRunner::FreeFlightRunner(const FreeFlightConfig& cfg, const RunContext& ctx)
    : m_cfg(cfg),
      m_ctx(ctx),
      m_flow(cfg.flow),
      m_far_field(freestream_state(cfg.flow.freestream)),
      m_scales(cfg.flow.scales),
      m_time_unit(cfg.flow.scales.time()) {
  if (!m_scales.dimensional)
    throw InputError("free flight: the case must be dimensional (Mach and altitude)");
  if (m_cfg.stores.empty()) throw InputError("free flight: no store to fly");
  if (m_cfg.snapshot_every > 0) m_flow.output.every = m_cfg.snapshot_every;
  m_body_of.assign(m_flow.bodies.size(), {-1, -1});
  motion::GravityField g{m_cfg.gravity, m_cfg.atmosphere.release_altitude, 0.0};
  for (std::size_t i = 0; i < m_cfg.stores.size(); ++i) {
    const FreeFlightStore& fs = m_cfg.stores[i];
    StoreRun s;
    s.cfg = &fs;
    const Vec3 cg = fs.motion.origin + rotate(normalized(fs.motion.attitude), fs.motion.body.cg);
    if (i == 0) g.release_y = cg.y;
    s.motion = std::make_unique<StoreMotion>(fs.motion, g);
    motion::TelemetryReference ref;
    ref.release_position_inertial = s.motion->release_cg();
    ref.release_altitude = g.altitude(s.motion->release_cg());
    const FlowBodyConfig& fb = m_flow.bodies[std::size_t(fs.flow_body)];
    ref.area = fb.reference_area * m_scales.area();
    ref.length = fb.reference_length * m_scales.length;
    s.telemetry = motion::TelemetryFrame(ref);
    s.frozen = s.motion->integrator().zero_loads();
    s.hinge_moment.assign(fs.motion.body.components.size(), Vec3{});
    for (const motion::HingedComponent& c : fs.motion.body.components) s.hinge_names.push_back(c.name);
    s.ejector_names = ejector_column_names(fs.motion.ejectors);
    m_body_of[std::size_t(fs.flow_body)] = {int(i), -1};
    for (std::size_t c = 0; c < fs.component_flow_body.size(); ++c)
      if (fs.component_flow_body[c] >= 0)
        m_body_of[std::size_t(fs.component_flow_body[c])] = {int(i), int(c)};
    m_stores.push_back(std::move(s));
  }
  if (m_cfg.mode == FreeFlightMode::translating)
    for (std::size_t i = 0; i < m_cfg.stores.size(); ++i)
      if (m_cfg.stores[i].translating_core)
        m_core_watch.push_back({int(i), *m_cfg.stores[i].translating_core});
  m_captive = m_cfg.captive.enabled;
  // Released at the start when there is no captive phase and the release time is 0 (as a trajectory run).
  if (!m_captive)
    for (StoreRun& s : m_stores)
      if (s.cfg->motion.release_time <= 0.0) s.motion->release();

  FlowMotionHooks& h = m_hooks;
  h.frame_now = [this] { return frame_now(); };
  h.initial_loads = [this](const std::vector<flow::WallLoads>& l) {
    m_step_start_loads = l;
    set_loads(l);
  };
  h.advance = [this](long, double t0, double t1) { return advance(t0, t1, true); };
  if (m_cfg.motion_update == MotionUpdate::per_sub_iteration)
    h.sub_iterate = [this](int m, const std::vector<flow::WallLoads>& l) { return sub_iterate(m, l); };
  h.undo = [this] { undo(); };
  if (m_cfg.atmosphere.model == motion::AtmosphereModel::us1976)
    h.freestream = [this](double t) { return m_far_field = freestream(t); };
  h.record = [this](long step, double t1, const std::vector<flow::WallLoads>& l) {
    return record(step, t1, l);
  };
  h.more_steps = [this] {
    if (m_stop) return false;
    if (m_captive) return true;
    if (flight_time(m_t1) >= m_cfg.end_time * (1.0 - 1e-9) && m_flight_steps > 0) {
      if (m_stop_reason.empty())
        m_stop_reason = fmt::format("end of the flight: t = {:.6g} s of flight after {} steps",
                                    flight_time(m_t1), m_flight_steps);
      return false;
    }
    for (const StoreRun& s : m_stores)
      if (m_cfg.stop_at_ground && altitude_of(s) <= 0.0) {
        if (m_stop_reason.empty())
          m_stop_reason = fmt::format("store \"{}\" is at the ground (t = {:.6g} s of flight)",
                                      s.cfg->motion.body.name, flight_time(m_t1));
        return false;
      }
    return true;
  };

  h.open_histories = [this](const RunContext& c, bool restart, long step) {
    open_histories(c, restart, step);
  };
  h.sync = [this] {
    parallel::collectively([&] {
      if (!parallel::is_root()) return;
      for (StoreRun& s : m_stores) {
        s.history.sync();
        if (s.writer.is_open()) s.writer.sync();
      }
    });
  };
  h.save = [this] { return save(); };
  h.restore = [this](const std::vector<double>& v) { restore(v); };
  h.progress_note = [this] { return progress_note(); };
  h.stop_reason = [this] { return m_stop_reason; };
  h.end_time = [this] { return m_cfg.end_time; };
  // The motion's physics in the checkpoint: a restart with other masses, modes or atmospheres is refused.
  TrajectoryConfig tc;
  for (const FreeFlightStore& s : m_cfg.stores) tc.bodies.push_back(s.motion);
  tc.atmosphere = m_cfg.atmosphere;
  tc.gravity = m_cfg.gravity;
  tc.air_velocity = m_cfg.air_velocity;
  tc.dt = 1.0;
  tc.end_time = m_cfg.end_time;
  for (DeckEntry e : trajectory_deck_entries(tc)) {
    e.key = "free_flight." + e.key;
    h.deck_entries.push_back(e);
  }
  h.deck_entries.push_back({"free_flight.mode", std::string(name_of(m_cfg.mode))});
  h.deck_entries.push_back({"free_flight.motion_update", std::string(name_of(m_cfg.motion_update))});
  h.deck_entries.push_back({"free_flight.apply_loads", m_cfg.apply_loads ? "true" : "false"});
  // The captive phase's settings are stop conditions: a restart may change them (more steps, other limits).
  const CaptiveConfig& cap = m_cfg.captive;
  h.deck_entries.push_back(
      {"free_flight.captive",
       cap.enabled
           ? fmt::format(
                 "window {}, at least {} and at most {} steps, limits ({}, {}, {}) N ({}, {}, {}) N m",
                 cap.window, cap.min_steps, cap.max_steps, cap.force_limit.x, cap.force_limit.y,
                 cap.force_limit.z, cap.moment_limit.x, cap.moment_limit.y, cap.moment_limit.z)
           : std::string("off"),
       EntryRole::stop});
}

// Frame C and every flow body from the stores' states (DESIGN.md "The pinned mode, precisely"): a body's
// pose in I maps its grid (non-dimensional) into I; a component's is its store's times its hinge transform
// (the store's translation enters once); frame C follows the first store's CG in the pinned mode.
std::pair<Vec3, Vec3> FreeFlightRunner::frame_offset_velocity() const {
  if (m_cfg.mode != FreeFlightMode::pinned) return {};
  const StoreRun& s = m_stores.front();
  return {(s.motion->state().main.position - s.motion->release_cg()) / m_scales.length,
          s.motion->state().main.velocity / m_scales.speed_of_sound};
}

FrameState FreeFlightRunner::frame_now() const {
  FrameState fs;
  fs.time = 0.0;
  fs.inertial.assign(m_flow.bodies.size(), motion::BodyKinematics{});
  for (std::size_t b = 0; b < m_flow.bodies.size(); ++b) {
    const auto [si, ci] = m_body_of[b];
    if (si < 0) continue;  // held at its reference pose in I
    const StoreRun& s = m_stores[std::size_t(si)];
    fs.inertial[b] = store_body_kinematics(s.cfg->motion.body, s.motion->state(), ci, m_scales);
  }
  std::tie(fs.offset, fs.velocity) = frame_offset_velocity();
  set_poses_in_c(fs);
  return fs;
}

// The flow's loads (non-dimensional, C = I axes, about each body's reference point: the main body's and
// each component's CG) as the 6-DOF takes them: SI, inertial axes, about each CG; with them each
// component's moment about its hinge point.
void FreeFlightRunner::set_loads(const std::vector<flow::WallLoads>& loads) {
  const double F = m_scales.force(), M = m_scales.moment();
  for (StoreRun& s : m_stores) {
    s.frozen.main = {};
    for (Loads& l : s.frozen.components) l = {};
  }
  for (std::size_t b = 0; b < loads.size() && b < m_body_of.size(); ++b) {
    const auto [si, ci] = m_body_of[b];
    if (si < 0) continue;
    StoreRun& s = m_stores[std::size_t(si)];
    const Loads l{loads[b].force * F, loads[b].moment * M};
    if (ci < 0) {
      s.frozen.main = l;
    } else {
      s.frozen.components[std::size_t(ci)] = l;
      const motion::HingedComponent& c = s.cfg->motion.body.components[std::size_t(ci)];
      const motion::RigidBodyState& st = s.motion->state().main;
      const Mat3 r = to_matrix(normalized(st.attitude));
      const Vec3 origin = st.position - r * s.cfg->motion.body.cg;
      const double angle = s.motion->state().components[std::size_t(ci)].angle;
      const Vec3 cg = r * motion::component_to_main(c, angle).apply(c.cg) + origin;
      const Vec3 hinge_point = r * c.hinge_point + origin;
      s.hinge_moment[std::size_t(ci)] = l.moment + cross(cg - hinge_point, l.force);
    }
  }
}

FrameState FreeFlightRunner::advance(double t0, double t1, bool keep_start) {
  const auto c0 = clock::now();
  if (keep_start) {
    m_saved.clear();
    for (const StoreRun& s : m_stores)
      m_saved.push_back({s.motion->released(), s.motion->state(), s.motion->ejectors()});
    m_t0 = t0;
    m_t1 = t1;
  }
  if (!m_captive) {
    const double tau0 = flight_time(t0), tau1 = flight_time(t1);
    for (StoreRun& s : m_stores) {
      PieceLoads piece;
      if (m_cfg.apply_loads)
        piece = [&s](const MultibodyState&, ExternalLoads& out) {
          out.main = s.frozen.main;
          for (std::size_t c = 0; c < out.components.size(); ++c) out.components[c] = s.frozen.components[c];
        };
      s.motion->step(tau0, tau1, {}, piece);
      if (!s.motion->finite())
        throw RunError(
            fmt::format("store \"{}\": the motion is no longer finite (NaN or infinity) in the step "
                        "from t = {} s to {} s of flight",
                        s.cfg->motion.body.name, tau0, tau1));
      if (m_cfg.atmosphere.model == motion::AtmosphereModel::us1976) (void)air_at(s);
    }
  }
  m_coupling_seconds += std::chrono::duration<double>(clock::now() - c0).count();
  FrameState fs = frame_now();
  fs.time = t1;
  return fs;
}

// The latest iterate's loads averaged with those the step started from, frozen over the step again
// from its start: a trapezoidal (second-order) coupling in place of the lagged loads.
FrameState FreeFlightRunner::sub_iterate(int, const std::vector<flow::WallLoads>& loads) {
  std::vector<flow::WallLoads> mean = loads;
  for (std::size_t b = 0; b < mean.size() && b < m_step_start_loads.size(); ++b) {
    mean[b].force = 0.5 * (loads[b].force + m_step_start_loads[b].force);
    mean[b].moment = 0.5 * (loads[b].moment + m_step_start_loads[b].moment);
  }
  for (std::size_t i = 0; i < m_stores.size(); ++i)
    m_stores[i].motion->set(m_saved[i].released, m_saved[i].state, m_saved[i].ejectors);
  set_loads(mean);
  FrameState fs = advance(m_t0, m_t1, false);
  set_loads(m_step_start_loads);  // the step's own frozen loads stay those of its start
  return fs;
}

void FreeFlightRunner::undo() {
  for (std::size_t i = 0; i < m_stores.size() && i < m_saved.size(); ++i)
    m_stores[i].motion->set(m_saved[i].released, m_saved[i].state, m_saved[i].ejectors);
  set_loads(m_step_start_loads);
}

motion::AtmosphereState FreeFlightRunner::air_at(const StoreRun& s) const {
  const double alt = altitude_of(s);
  try {
    return m_cfg.atmosphere.at(alt);
  } catch (const std::domain_error& e) {
    throw RunError(fmt::format("store \"{}\": altitude {:.1f} m is outside the atmosphere model: {}",
                               s.cfg->motion.body.name, alt, e.what()));
  }
}

// The far field at the first store's altitude (DESIGN.md: the 1976 atmosphere non-dimensionalized by the
// release values; the air's velocity relative to I stays the release free stream).
void FreeFlightRunner::update_air_data(StoreRun& s) const {
  s.altitude = altitude_of(s);
  s.mach = norm(s.motion->state().main.velocity - m_cfg.air_velocity) / air_at(s).speed_of_sound;
}

Vec5 FreeFlightRunner::freestream(double) const {
  Vec5 w = freestream_state(m_flow.freestream);
  const motion::AtmosphereState now = air_at(m_stores.front());
  const motion::AtmosphereState rel = m_cfg.atmosphere.at(m_cfg.atmosphere.release_altitude);
  w[0] = now.density / rel.density;
  w[4] = now.pressure / rel.pressure * w[4];
  return w;
}

bool FreeFlightRunner::captive_converged(std::string& report) const {
  const CaptiveConfig& c = m_cfg.captive;
  if (long(m_window.size()) < c.window) return false;
  bool ok = m_captive_steps >= c.min_steps;
  report.clear();
  const std::size_t n = m_window.front().size();
  for (std::size_t k = 0; k < n; ++k) {
    double mean = 0.0;
    for (const std::vector<double>& row : m_window) mean += row[k];
    mean /= double(m_window.size());
    double var = 0.0;
    for (const std::vector<double>& row : m_window) var += (row[k] - mean) * (row[k] - mean);
    const double sd = std::sqrt(var / double(m_window.size()));
    const int axis = int(k % 6);
    const double limit = axis < 3 ? c.force_limit[axis] : c.moment_limit[axis - 3];
    ok = ok && sd <= limit;
    static const char* names[] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
    report +=
        fmt::format("{}{} {:.3g}{}", report.empty() ? "" : ", ", names[axis], sd, axis < 3 ? " N" : " N m");
  }
  return ok;
}

void FreeFlightRunner::end_captive(double t) {
  m_captive = false;
  m_captive_end = t;
  for (StoreRun& s : m_stores) {
    if (s.cfg->motion.release_time <= 0.0) s.motion->release();
    if (parallel::is_root()) open_telemetry(s, false);
    write_telemetry(s, 0.0);
  }
}

StepEnd FreeFlightRunner::record(long step, double t1, const std::vector<flow::WallLoads>& loads) {
  const auto c0 = clock::now();
  m_step_start_loads = loads;
  set_loads(loads);
  if (m_captive) {
    ++m_captive_steps;
    std::vector<double> row;
    for (const StoreRun& s : m_stores) {
      const Mat3 r = to_matrix(normalized(s.motion->state().main.attitude));
      const Vec3 f = transpose(r) * s.frozen.main.force, m = transpose(r) * s.frozen.main.moment;
      row.insert(row.end(), {f.x, f.y, f.z, m.x, m.y, m.z});
    }
    m_window.push_back(row);
    while (long(m_window.size()) > m_cfg.captive.window) m_window.pop_front();
  } else {
    ++m_flight_steps;
  }
  for (StoreRun& s : m_stores) update_air_data(s);
  parallel::collectively([&] {
    for (StoreRun& s : m_stores) {
      write_history(s, step, t1);
      if (!m_captive && (m_flight_steps % std::max(1L, m_cfg.telemetry_every) == 0))
        write_telemetry(s, flight_time(t1));
      if (parallel::is_root()) {
        s.history.flush();
        if (s.writer.is_open()) s.writer.flush();
      }
    }
  });
  StepEnd end = StepEnd::go_on;
  if (m_captive) {
    std::string report;
    if (captive_converged(report)) {
      log::info("captive solution converged after {} steps: standard deviations over the last {} steps {}",
                m_captive_steps, m_cfg.captive.window, report);
      m_captive_report = report;
      end_captive(t1);
    } else if (m_captive_steps >= m_cfg.captive.max_steps) {
      captive_converged(report);
      m_captive_failed = true;
      m_captive_report = report;
      m_stop = true;
      m_stop_reason = fmt::format(
          "the captive solution did not converge in {} steps ([captive] max_steps): "
          "standard deviations over the last {} steps {}",
          m_captive_steps, m_window.size(), report);
      end = StepEnd::stop;
    }
  } else {
    watch_cores(t1);
    for (const StoreRun& s : m_stores)
      if (m_cfg.stop_at_ground && s.altitude <= 0.0 && !m_stop) {
        m_stop = true;
        m_stop_reason = fmt::format("store \"{}\" reached the ground at t = {:.6g} s of flight (step {})",
                                    s.cfg->motion.body.name, flight_time(t1), step);
        end = StepEnd::stop;
      }
  }
  m_t1 = t1;
  m_coupling_seconds += std::chrono::duration<double>(clock::now() - c0).count();
  return end;
}

void FreeFlightRunner::watch_cores(double t1) {
  static constexpr char axis[] = "xyz";
  const double grid_unit = m_scales.length * m_flow.grid_scale;  // m
  for (CoreWatch& w : m_core_watch) {
    if (w.warned) continue;
    const StoreRun& s = m_stores[std::size_t(w.store)];
    const Vec3 cg = s.motion->state().main.position;  // C is I in the translating mode
    const int d = axis_leaving_core(w.core, cg);
    if (d < 0) continue;
    w.warned = true;
    log::warn(
        "warning: at {:.6g} s of flight store \"{}\" has left its translating background's uniform core: "
        "along {} its CG is at {:.6g}, and the sphere of radius {:.6g} about it that the core was sized "
        "to hold (its grids turned any way) passes the core's span, {:.6g} to {:.6g} (grid units). From "
        "here the interface mesh's outer fringe takes its donors from stretched cells, and past the box "
        "from none: give [store.background] the whole path, fall_distance (-y) and drift_distance (+x)",
        flight_time(t1), s.cfg->motion.body.name, axis[d], cg[d] / grid_unit, w.core.radius / grid_unit,
        w.core.lo[d] / grid_unit, w.core.hi[d] / grid_unit);
  }
}

void FreeFlightRunner::open_telemetry(StoreRun& s, bool resume) {
  const std::filesystem::path file = telemetry_file(m_ctx.output_dir, s.cfg->motion.body.name);
  if (resume)
    s.writer = TelemetryWriter::resume(file, m_cfg.units, s.hinge_names, flight_time(m_t1), s.ejector_names);
  else
    s.writer = TelemetryWriter(file, m_cfg.units, s.hinge_names, s.ejector_names);
}

void FreeFlightRunner::write_telemetry(StoreRun& s, double tau) {
  const MultibodyState& st = s.motion->state();
  motion::Loads l = s.frozen.main;  // the flow's, then the ejectors' (as a trajectory run reports)
  s.motion->add_ejector_loads(st.main, tau, l);
  const motion::TelemetrySample sample =
      s.telemetry.sample(s.motion->telemetry_input(tau, l, m_cfg.air_velocity, air_at(s)));
  std::vector<double> angles;
  for (const motion::ComponentState& c : st.components) angles.push_back(c.angle);
  std::vector<EjectorTelemetry> ej;
  for (std::size_t e = 0; e < s.cfg->motion.ejectors.size(); ++e)
    ej.push_back(s.motion->ejector_telemetry(e, tau));
  if (parallel::is_root()) s.writer.write(sample, angles, ej);
}

void FreeFlightRunner::write_history(StoreRun& s, long step, double t) {
  if (!parallel::is_root()) return;
  const UnitNames u = unit_names(m_cfg.units);
  const MultibodyState& st = s.motion->state();
  const Mat3 r = to_matrix(normalized(st.main.attitude));
  const Vec3 e = cfd_euler(r) / constants::deg;
  const Vec3 w = st.main.omega / constants::deg;
  const auto [offset, velocity] = frame_offset_velocity();
  const Vec3 xc = offset * m_scales.length, vc = velocity * m_scales.speed_of_sound;
  const FlightPhase phase = m_captive              ? FlightPhase::captive
                            : s.motion->released() ? FlightPhase::free
                                                   : FlightPhase::held;
  std::vector<double> row = {double(step), t * m_time_unit, m_captive ? 0.0 : flight_time(t)};
  const auto put = [&row](const Vec3& x, double scale) {
    row.insert(row.end(), {x.x * scale, x.y * scale, x.z * scale});
  };
  put(st.main.position, u.length);
  put(st.main.velocity, u.velocity);
  put(e, 1.0);
  put(w, 1.0);
  put(xc, u.length);
  put(vc, u.velocity);
  put(s.frozen.main.force, u.force);
  put(s.frozen.main.moment, u.moment);
  row.insert(row.end(), {s.mach, s.altitude * u.length, double(int(phase))});
  const Vec5& far = m_far_field;
  row.insert(row.end(), {far[0] * m_scales.density * u.density, far[4] * m_scales.pressure() * u.pressure});
  for (std::size_t c = 0; c < st.components.size(); ++c) {
    const motion::HingedComponent& hc = s.cfg->motion.body.components[c];
    const Vec3 axis = r * hc.hinge_axis;
    row.insert(row.end(), {st.components[c].angle / constants::deg, st.components[c].rate / constants::deg,
                           dot(s.hinge_moment[c], axis) * u.moment});
  }
  s.history.row(row);
}

void FreeFlightRunner::open_histories(const RunContext& ctx, bool restart, long step) {
  parallel::collectively([&] {
    for (StoreRun& s : m_stores) {
      const std::filesystem::path file = motion_history_file(ctx.output_dir, s.cfg->motion.body.name);
      ctx.record_output(file);
      ctx.record_output(telemetry_file(ctx.output_dir, s.cfg->motion.body.name));
      if (!parallel::is_root()) continue;
      const std::vector<std::string> columns = motion_columns(m_cfg.units, s.hinge_names);
      if (restart) {
        // A restart into a new folder carries the histories written so far along.
        for (const std::filesystem::path& f :
             {file, telemetry_file(ctx.output_dir, s.cfg->motion.body.name)}) {
          const std::filesystem::path old = ctx.restart_from.parent_path() / f.filename();
          if (!std::filesystem::exists(f) && std::filesystem::exists(old)) std::filesystem::copy_file(old, f);
        }
        io::cut_csv_back(file, columns, double(step), "motion history", step > 0);
        s.history = io::CsvTable::append(file, columns);
        if (!m_captive) open_telemetry(s, true);
      } else {
        s.history = io::CsvTable(file, columns);
      }
    }
    if (!restart) {
      // Step 0: the carriage state (and, without a captive phase, the telemetry's first row).
      for (StoreRun& s : m_stores) {
        if (!m_captive) {
          if (parallel::is_root()) open_telemetry(s, false);
          write_telemetry(s, 0.0);
        }
        update_air_data(s);
        write_history(s, 0, 0.0);
        if (parallel::is_root()) {
          s.history.flush();
          if (s.writer.is_open()) s.writer.flush();
        }
      }
    }
  });
}

// The motion state as doubles: the run's phase, then per store its state, ejectors and the loads frozen
// over the next step, then the captive window.
std::vector<double> FreeFlightRunner::save() const {
  std::vector<double> v = {m_captive ? 1.0 : 0.0, m_captive_end, double(m_captive_steps),
                           double(m_flight_steps), m_t1};
  const auto put = [&](const Vec3& x) { v.insert(v.end(), {x.x, x.y, x.z}); };
  for (const StoreRun& s : m_stores) {
    const MultibodyState& st = s.motion->state();
    v.push_back(s.motion->released() ? 1.0 : 0.0);
    put(st.main.position);
    put(st.main.velocity);
    v.insert(v.end(), {st.main.attitude.w, st.main.attitude.x, st.main.attitude.y, st.main.attitude.z});
    put(st.main.omega);
    for (const motion::ComponentState& c : st.components) v.insert(v.end(), {c.angle, c.rate});
    for (const motion::EjectorState& e : s.motion->ejectors()) {
      v.push_back(e.active ? 1.0 : 0.0);
      put(e.point_at_release);
      put(e.direction_at_release);
      v.push_back(double(e.segment));
    }
    v.push_back(s.telemetry.last_roll());
    put(s.frozen.main.force);
    put(s.frozen.main.moment);
    for (const Loads& l : s.frozen.components) {
      put(l.force);
      put(l.moment);
    }
    for (const Vec3& h : s.hinge_moment) put(h);
  }
  v.push_back(double(m_window.size()));
  for (const std::vector<double>& row : m_window) v.insert(v.end(), row.begin(), row.end());
  return v;
}

void FreeFlightRunner::restore(const std::vector<double>& v) {
  std::size_t at = 0;
  const auto need = [&](std::size_t n) {
    if (at + n > v.size()) throw InputError("the checkpoint's free-flight state is shorter than this case's");
  };
  const auto get = [&]() {
    need(1);
    return v[at++];
  };
  const auto vec = [&]() {
    need(3);
    const Vec3 x{v[at], v[at + 1], v[at + 2]};
    at += 3;
    return x;
  };
  m_captive = get() != 0.0;
  m_captive_end = get();
  m_captive_steps = long(get());
  m_flight_steps = long(get());
  m_t1 = get();
  for (StoreRun& s : m_stores) {
    MultibodyState st = s.motion->state();
    const bool released = get() != 0.0;
    st.main.position = vec();
    st.main.velocity = vec();
    st.main.attitude.w = get();
    st.main.attitude.x = get();
    st.main.attitude.y = get();
    st.main.attitude.z = get();
    st.main.omega = vec();
    for (motion::ComponentState& c : st.components) {
      c.angle = get();
      c.rate = get();
    }
    std::vector<motion::EjectorState> ej = s.motion->ejectors();
    for (motion::EjectorState& e : ej) {
      e.active = get() != 0.0;
      e.point_at_release = vec();
      e.direction_at_release = vec();
      e.segment = int(get());
    }
    s.motion->set(released, st, ej);
    s.telemetry.resume(get());
    s.frozen.main.force = vec();
    s.frozen.main.moment = vec();
    for (Loads& l : s.frozen.components) {
      l.force = vec();
      l.moment = vec();
    }
    for (Vec3& h : s.hinge_moment) h = vec();
  }
  const std::size_t rows = std::size_t(get());
  m_window.clear();
  const std::size_t per_row = 6 * m_stores.size();
  for (std::size_t r = 0; r < rows; ++r) {
    need(per_row);
    m_window.emplace_back(v.begin() + long(at), v.begin() + long(at + per_row));
    at += per_row;
  }
  if (at != v.size()) throw InputError("the checkpoint's free-flight state is longer than this case's");
  // The loads the next step starts from, as the flow would give them (non-dimensional, C axes).
  m_step_start_loads.assign(m_flow.bodies.size(), flow::WallLoads{});
  const double F = m_scales.force(), M = m_scales.moment();
  for (std::size_t b = 0; b < m_body_of.size(); ++b) {
    const auto [si, ci] = m_body_of[b];
    if (si < 0) continue;
    const StoreRun& s = m_stores[std::size_t(si)];
    const Loads& l = ci < 0 ? s.frozen.main : s.frozen.components[std::size_t(ci)];
    m_step_start_loads[b].force = l.force / F;
    m_step_start_loads[b].moment = l.moment / M;
  }
}

std::string FreeFlightRunner::progress_note() const {
  const StoreRun& s = m_stores.front();
  if (m_captive) return fmt::format("captive step {}", m_captive_steps);
  return fmt::format("t {:.4f} s  Mach {:.3f}  alt {:.0f} m", flight_time(m_t1), s.mach, s.altitude);
}

FreeFlightResult FreeFlightRunner::run() {
  FreeFlightResult r;
  r.flow = run_flow(m_flow, m_ctx, &m_hooks, m_cfg.initial_solution);
  r.flight_time = m_captive ? 0.0 : flight_time(m_t1);
  r.captive_steps = m_captive_steps;
  r.stop_reason = r.flow.stop_reason;
  r.coupling_seconds = m_coupling_seconds + r.flow.loads_seconds;
  if (m_captive_failed)
    throw RunError(
        fmt::format("{}; the checkpoint of step {} is kept in {}: raise max_steps or the limits, or "
                    "restart from it with more steps",
                    m_stop_reason, r.flow.steps, r.flow.checkpoint.string()));
  if (!r.flow.already_finished)
    log::info(
        "free flight: {:.6g} s of flight in {} steps ({} captive); coupling (loads, motion, poses) {:.3f} s",
        r.flight_time, r.flow.steps, r.captive_steps, r.coupling_seconds);
  return r;
}

}  // namespace

motion::BodyKinematics store_body_kinematics(const motion::MultibodyDefinition& def, const MultibodyState& s,
                                             int component, const ReferenceScales& scales) {
  const double L = scales.length, a = scales.speed_of_sound, T = scales.time();
  const motion::RigidBodyState& st = s.main;
  const Mat3 r = to_matrix(normalized(st.attitude));
  const Vec3 omega = r * st.omega;               // I axes, rad/s
  const Vec3 origin = st.position - r * def.cg;  // m
  motion::BodyKinematics k;
  if (component < 0) {
    k.pose = RigidTransform{r, origin / L};
    k.velocity = (st.velocity + cross(omega, origin - st.position)) / a;
    k.omega = omega * T;
    return k;
  }
  const motion::HingedComponent& c = def.components[std::size_t(component)];
  const motion::ComponentState& cs = s.components[std::size_t(component)];
  const RigidTransform hinge = motion::hinge_transform(c, cs.angle);  // main-body frame, m
  const Vec3 o = r * hinge.t + origin;                                // the component frame's origin in I
  const Vec3 omega_h = r * (c.hinge_axis * cs.rate);
  const Vec3 hinge_point = r * c.hinge_point + origin;
  k.pose = RigidTransform{r * hinge.R, o / L};
  k.velocity = (st.velocity + cross(omega, o - st.position) + cross(omega_h, o - hinge_point)) / a;
  k.omega = (omega + omega_h) * T;
  return k;
}

FreeFlightResult run_free_flight(const FreeFlightConfig& cfg, const RunContext& ctx) {
  FreeFlightRunner runner(cfg, ctx);
  return runner.run();
}

RestartCheck check_free_flight_restart(const FreeFlightConfig& cfg, const std::filesystem::path& checkpoint) {
  // The flow's checks (grids, numerics, piece counts) with the motion's deck entries.
  RunContext ctx;
  ctx.restart_from = checkpoint;
  const FreeFlightRunner runner(cfg, ctx);
  return check_flow_restart(runner.flow(), checkpoint, runner.hooks().deck_entries);
}

std::string summarize(const FreeFlightConfig& cfg) {
  using constants::deg;
  std::string s = summarize(cfg.flow);
  s += fmt::format(
      "free flight: {} mode, atmosphere {} from {:.1f} m, {} s of flight{}; motion updated {}{}\n",
      name_of(cfg.mode), name_of(cfg.atmosphere.model), cfg.atmosphere.release_altitude, cfg.end_time,
      cfg.stop_at_ground ? " or the ground" : "",
      cfg.motion_update == MotionUpdate::per_step ? "once a step (loads frozen over it)"
                                                  : "after every Newton sub-iteration",
      cfg.apply_loads ? "" : "; the flow's loads NOT applied (ballistic)");
  if (cfg.captive.enabled)
    s += fmt::format(
        "  captive phase: until the load standard deviations over {} steps are within ({:.3g}, {:.3g}, "
        "{:.3g}) N and ({:.3g}, {:.3g}, {:.3g}) N m, {}at most {} steps\n",
        cfg.captive.window, cfg.captive.force_limit.x, cfg.captive.force_limit.y, cfg.captive.force_limit.z,
        cfg.captive.moment_limit.x, cfg.captive.moment_limit.y, cfg.captive.moment_limit.z,
        cfg.captive.min_steps > 0 ? fmt::format("at least {}, ", cfg.captive.min_steps) : std::string(),
        cfg.captive.max_steps);
  if (!cfg.initial_solution.empty())
    s += fmt::format("  starting from the solution {}\n", cfg.initial_solution.string());
  for (const FreeFlightStore& st : cfg.stores) {
    const TrajectoryBody& b = st.motion;
    const Euler321 e = euler321_from_matrix(cfd_to_gandc * to_matrix(b.attitude) * cfd_to_gandc);
    s += fmt::format(
        "  store \"{}\": {:.4g} kg, CG ({:.4g}, {:.4g}, {:.4g}) m, released at {} s of flight, "
        "yaw/pitch/roll {:.2f}/{:.2f}/{:.2f} deg, {} component(s), {} ejector(s)\n",
        b.body.name, b.body.main.mass, b.body.cg.x, b.body.cg.y, b.body.cg.z, b.release_time, e.yaw / deg,
        e.pitch / deg, e.roll / deg, b.body.components.size(), b.ejectors.size());
  }
  return s;
}

std::filesystem::path motion_history_file(const std::filesystem::path& dir, const std::string& body_name) {
  return dir / ("motion_" + body_name + ".csv");
}

}  // namespace freeflight::coupling
