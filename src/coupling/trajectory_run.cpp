#include "coupling/trajectory_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"
#include "core/freestream_direction.hpp"
#include "core/log.hpp"
#include "coupling/restart_deck.hpp"
#include "coupling/run_loop.hpp"
#include "coupling/store_motion.hpp"
#include "coupling/trajectory_checkpoint.hpp"
#include "motion/telemetry_frame.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {

namespace {

using motion::ExternalLoads;
using motion::Loads;
using motion::MultibodyState;

// Everything one body needs during the run.
struct BodyRun {
  const TrajectoryBody* cfg = nullptr;
  std::unique_ptr<StoreMotion> motion;
  motion::TelemetryFrame telemetry;
  TelemetryWriter writer;
  std::vector<double> hinge_angles;
  std::vector<EjectorTelemetry> ejector_telemetry;
  double mach = 0.0;  // at the last step that computed it (for the progress line between telemetry rows)
  const MultibodyState& state() const { return motion->state(); }
  const motion::MultibodyIntegrator& integ() const { return motion->integrator(); }
};

class Runner {
 public:
  Runner(const TrajectoryConfig& cfg, const RunContext& ctx) : m_cfg(cfg), m_ctx(ctx) {}
  TrajectoryResult run();
  // Sets the bodies up and, for a restart, restores them (InputError for a checkpoint of another deck).
  // Writes nothing.
  void prepare();
  // Why the restored run is already done under this deck; empty when it is not.
  std::string finished_reason();
  long step() const { return m_step; }
  const std::vector<std::string>& allowed_changes() const { return m_allowed; }

 private:
  void setup_body(const TrajectoryBody& b);
  motion::AtmosphereState air_at(const motion::GravityField& g, const Vec3& position) const;
  motion::AeroLoads aero(const BodyRun& b, const motion::RigidBodyState& s) const;
  Loads body_loads(const BodyRun& b, const motion::RigidBodyState& s, double t, bool with_aero,
                   motion::AeroLoads* aero_out = nullptr) const;
  void sample(BodyRun& b, double t, double* mach_out);
  double mach_of(const BodyRun& b) const;
  void checkpoint(long step, const std::string& stop_reason);
  void restore();
  long total_steps() const { return static_cast<long>(std::ceil(m_cfg.end_time / m_cfg.dt - 1e-9)); }
  // The run skeleton's hooks (coupling/run_loop.hpp) and what they call.
  bool restart_finished();
  RunDriver driver();
  void open_telemetry();
  void take_step();
  void check_stops(const BodyRun& b, double a0, double alt, double m, double t, double t1);

  const TrajectoryConfig& m_cfg;
  const RunContext& m_ctx;
  std::vector<BodyRun> m_bodies;
  long m_step = 0;
  CheckpointMeta m_meta;  // what the checkpoints record of the deck
  std::vector<std::string> m_allowed;
  TrajectoryResult m_result;
  // The step in hand: the first body's Mach number and altitude at its end (the progress line), and
  // the failure that sent every body back to the step's start (empty: none).
  double m_mach = 0.0, m_altitude = 0.0;
  std::string m_failure;
};

motion::AtmosphereState Runner::air_at(const motion::GravityField& g, const Vec3& position) const {
  const double alt = g.altitude(position);
  try {
    return m_cfg.atmosphere.at(alt);
  } catch (const std::domain_error& e) {
    throw RunError(fmt::format("altitude {:.1f} m is outside the atmosphere model: {}", alt, e.what()));
  }
}

motion::AeroLoads Runner::aero(const BodyRun& b, const motion::RigidBodyState& s) const {
  motion::AeroInput in;
  in.attitude = normalized(s.attitude);
  in.cg_velocity_inertial = s.velocity;
  in.omega_body = s.omega;
  in.cg_body = b.cfg->body.cg;
  in.air_velocity_inertial = m_cfg.air_velocity;
  in.air = air_at(b.integ().gravity(), s.position);
  return motion::aero_loads(b.cfg->aero_table, b.cfg->aero_reference, in);
}

// The main body's external loads at state s: aero (when asked) plus the ejectors.
Loads Runner::body_loads(const BodyRun& b, const motion::RigidBodyState& s, double t, bool with_aero,
                         motion::AeroLoads* aero_out) const {
  Loads l;
  if (with_aero && b.cfg->loads == LoadSource::aero_table) {
    const motion::AeroLoads a = aero(b, s);
    l.force = a.force_inertial;
    l.moment = a.moment_inertial;
    if (aero_out) *aero_out = a;
  }
  b.motion->add_ejector_loads(s, t, l);
  return l;
}

void Runner::setup_body(const TrajectoryBody& tb) {
  BodyRun b;
  b.cfg = &tb;
  const Vec3 cg = tb.origin + rotate(normalized(tb.attitude), tb.body.cg);
  motion::GravityField g{m_cfg.gravity, m_cfg.atmosphere.release_altitude,
                         m_bodies.empty() ? cg.y : m_bodies.front().motion->release_cg().y};
  b.motion = std::make_unique<StoreMotion>(tb, g);
  motion::TelemetryReference ref;
  ref.release_position_inertial = b.motion->release_cg();
  ref.release_altitude = g.altitude(b.motion->release_cg());
  if (tb.loads == LoadSource::aero_table) {
    ref.area = tb.aero_reference.area;
    ref.length = tb.aero_reference.length;
  }
  b.telemetry = motion::TelemetryFrame(ref);
  b.hinge_angles.assign(tb.body.components.size(), 0.0);
  m_bodies.push_back(std::move(b));
}

void Runner::sample(BodyRun& b, double t, double* mach_out) {
  motion::AeroLoads a;
  const MultibodyState& st = b.state();
  const Loads l = body_loads(b, st.main, t, true, &a);
  const motion::TelemetrySample s = b.telemetry.sample(
      b.motion->telemetry_input(t, l, m_cfg.air_velocity, air_at(b.integ().gravity(), st.main.position)));
  if (mach_out) *mach_out = s.mach;
  for (std::size_t j = 0; j < b.hinge_angles.size(); ++j) b.hinge_angles[j] = st.components[j].angle;
  b.ejector_telemetry.resize(b.cfg->ejectors.size());
  for (std::size_t e = 0; e < b.cfg->ejectors.size(); ++e)
    b.ejector_telemetry[e] = b.motion->ejector_telemetry(e, t);
  if (parallel::is_root()) b.writer.write(s, b.hinge_angles, b.ejector_telemetry);
}

// The Mach number the telemetry would show now (speed relative to the air), without writing a row.
double Runner::mach_of(const BodyRun& b) const {
  const motion::AtmosphereState air = air_at(b.integ().gravity(), b.state().main.position);
  return norm(b.state().main.velocity - m_cfg.air_velocity) / air.speed_of_sound;
}

void Runner::checkpoint(long step, const std::string& stop_reason) {
  TrajectoryCheckpoint c;
  c.meta = m_meta;
  c.meta.stop_reason = stop_reason;
  c.step = step;
  c.dt = m_cfg.dt;
  for (const BodyRun& b : m_bodies)
    c.bodies.push_back(
        {b.cfg->body.name, b.motion->released(), b.state(), b.motion->ejectors(), b.telemetry.last_roll()});
  // Every rank integrates the same motion; rank 0 alone writes, and a failure to write stops them all.
  // The telemetry reaches the disk first: a checkpoint never stands for rows that could be lost.
  parallel::collectively([&] {
    if (!parallel::is_root()) return;
    for (BodyRun& b : m_bodies) b.writer.sync();
    write_trajectory_checkpoint(trajectory_checkpoint_file(m_ctx.output_dir), c);
  });
}

void Runner::restore() {
  const TrajectoryCheckpoint c = read_trajectory_checkpoint(m_ctx.restart_from);
  // The deck entries name any difference of physics; the structure checks below are a second line.
  m_allowed = check_restart_deck(m_ctx.restart_from.string(), c.meta.deck, m_meta.deck, c.meta.step);
  const auto mismatch = [&](const std::string& what) {
    return InputError(
        fmt::format("{}: {}; the checkpoint belongs to another case", m_ctx.restart_from.string(), what));
  };
  if (c.dt != m_cfg.dt) throw mismatch(fmt::format("its time step is {} s, the deck's {} s", c.dt, m_cfg.dt));
  if (c.bodies.size() != m_bodies.size()) throw mismatch("its number of bodies differs");
  for (std::size_t i = 0; i < m_bodies.size(); ++i) {
    BodyRun& b = m_bodies[i];
    const TrajectoryBodyCheckpoint& cb = c.bodies[i];
    if (cb.name != b.cfg->body.name)
      throw mismatch(fmt::format("it has body \"{}\", not \"{}\"", cb.name, b.cfg->body.name));
    if (cb.state.components.size() != b.state().components.size() ||
        cb.ejectors.size() != b.motion->ejectors().size())
      throw mismatch(fmt::format("body \"{}\" has other components or ejectors", cb.name));
    b.motion->set(cb.released, cb.state, cb.ejectors);
    b.telemetry.resume(cb.last_roll);
  }
  m_step = c.step;
}

void Runner::prepare() {
  if (m_cfg.bodies.empty()) throw InputError("trajectory: no body to fly");
  if (!(m_cfg.dt > 0.0)) throw InputError("trajectory: the time step must be positive");
  m_meta.deck = trajectory_deck_entries(m_cfg);
  m_meta.fingerprint = physics_fingerprint(m_meta.deck);
  m_bodies.reserve(m_cfg.bodies.size());
  for (const TrajectoryBody& b : m_cfg.bodies) setup_body(b);
  if (!m_ctx.restart_from.empty()) parallel::collectively([&] { restore(); });
}

std::string Runner::finished_reason() {
  if (m_step >= total_steps())
    return fmt::format("it reached its end time ({} s) at step {}", m_cfg.end_time, m_step);
  for (BodyRun& b : m_bodies) {
    if (m_cfg.stop_at_ground && b.integ().gravity().altitude(b.state().main.position) <= 0.0)
      return fmt::format("body \"{}\" reached the ground at step {}", b.cfg->body.name, m_step);
    if (m_cfg.stop_below_mach >= 0.0 && b.motion->released() &&
        aero(b, b.state().main).mach < m_cfg.stop_below_mach)
      return fmt::format("body \"{}\" fell below Mach {} at step {}", b.cfg->body.name, m_cfg.stop_below_mach,
                         m_step);
  }
  return {};
}

RunDriver Runner::driver() {
  RunDriver d;
  d.steps_done = [this] { return m_step; };
  d.open_histories = [this] { open_telemetry(); };
  d.more_steps = [this] {
    if (m_step < total_steps()) return true;
    m_result.stop_reason = "end time";
    return false;
  };
  d.step = [this](long) { take_step(); };
  // A stop request, and rank 0's wall-clock checkpoint decision, agreed over the ranks (one small
  // reduction per step, only with more than one rank). Every rank integrates the same motion, so a failed
  // step failed on every rank.
  d.reduce = [this](const StepRequests& r) {
    std::array<double, 2> agree = {-double(r.stop_signal), r.checkpoint_due ? -1.0 : 0.0};
    if (parallel::size() > 1) parallel::min(agree);
    StepAgreement a;
    a.verdict = m_failure.empty() ? StepVerdict::good : StepVerdict::failed;
    a.stop_signal = int(-agree[0]);
    a.checkpoint_due = agree[1] != 0.0;
    return a;
  };
  d.fail = [this] { throw RunError(m_failure); };
  d.record = [this] {
    // Every row of the step reaches the file at once (tail -f; a kill -9 loses no finished row).
    parallel::collectively([&] {
      if (parallel::is_root())
        for (BodyRun& b : m_bodies) b.writer.flush();
    });
    if (!m_result.stop_reason.empty()) return StepEnd::stop;
    return m_step >= total_steps() ? StepEnd::last : StepEnd::go_on;
  };
  d.checkpoint = [this](CheckpointLevel, const std::string& stop_reason) {
    checkpoint(m_step, stop_reason);  // after a failed step the state is back at its start already
    return GoodCheckpoint{trajectory_checkpoint_file(m_ctx.output_dir), m_step};
  };
  d.progress = [this] {
    ProgressInfo p;
    p.step = m_step;
    p.total_steps = total_steps();
    p.time = static_cast<double>(m_step) * m_cfg.dt;
    p.end_time = m_cfg.end_time;
    p.note = fmt::format("Mach {:.3f}  alt {:.0f} m", m_mach, m_altitude);
    m_ctx.progress(p);
  };
  d.finish = [this] {
    if (m_result.stop_reason == "end time")
      m_result.stop_note = fmt::format("stopped at the end time: t = {:.6g} s (step {})",
                                       static_cast<double>(m_step) * m_cfg.dt, m_step);
    return m_result.stop_reason;
  };
  return d;
}

// The telemetry files are rank 0's (every rank samples, so all take the same stop decisions).
void Runner::open_telemetry() {
  const bool restart = !m_ctx.restart_from.empty();
  parallel::collectively([&] {
    for (BodyRun& b : m_bodies) {
      std::vector<std::string> hinges;
      for (const motion::HingedComponent& c : b.cfg->body.components) hinges.push_back(c.name);
      const std::vector<std::string> ejectors = ejector_column_names(b.cfg->ejectors);
      const std::filesystem::path file = telemetry_file(m_ctx.output_dir, b.cfg->body.name);
      if (&b == &m_bodies.front())
        for (const std::filesystem::path& f :
             trajectory_checkpoint_files(trajectory_checkpoint_file(m_ctx.output_dir)))
          m_ctx.record_output(f);
      m_ctx.record_output(file);
      if (restart) {
        // A restart into a new directory carries the telemetry written so far along.
        const std::filesystem::path old = telemetry_file(m_ctx.restart_from.parent_path(), b.cfg->body.name);
        if (parallel::is_root()) {
          if (!std::filesystem::exists(file) && std::filesystem::exists(old))
            std::filesystem::copy_file(old, file);
          // Back to the last row an uninterrupted run has at this step: the last on the telemetry
          // grid (a finished run's extra final row goes, it is written again when the run ends).
          const long every = std::max(1L, m_cfg.telemetry_every);
          b.writer = TelemetryWriter::resume(
              file, m_cfg.units, hinges, static_cast<double>(m_step - m_step % every) * m_cfg.dt, ejectors);
        }
      } else {
        if (parallel::is_root()) b.writer = TelemetryWriter(file, m_cfg.units, hinges, ejectors);
        // Released at t = 0: the first row is the released store (its release rates, the ejectors
        // pushing), the state the first step starts from.
        if (b.cfg->release_time <= 0.0) b.motion->release();
        sample(b, 0.0, nullptr);
        if (parallel::is_root()) b.writer.flush();  // the header and first row at once (tail -f)
      }
    }
  });
}

// One step of every body as one unit: on a failure (motion no longer finite, altitude outside the
// atmosphere model) every body goes back to its state at the step's start, which the loop checkpoints
// before fail() names it.
void Runner::take_step() {
  const double dt = m_cfg.dt;
  const long total = total_steps();
  const double t = static_cast<double>(m_step) * dt;
  const double t1 = static_cast<double>(m_step + 1) * dt;
  struct Saved {
    bool released;
    MultibodyState state;
    std::vector<motion::EjectorState> ejectors;
  };
  std::vector<Saved> good;
  for (const BodyRun& b : m_bodies) good.push_back({b.motion->released(), b.state(), b.motion->ejectors()});
  const long step_before = m_step;
  std::vector<double> altitude_before;
  m_mach = 0.0;
  m_altitude = 0.0;
  m_failure.clear();
  try {
    for (BodyRun& b : m_bodies) {
      altitude_before.push_back(b.integ().gravity().altitude(b.state().main.position));
      const bool table = b.cfg->loads == LoadSource::aero_table;
      const bool per_stage = table && b.cfg->aero_update == AeroUpdate::per_stage;
      StageLoads stage;
      PieceLoads piece;
      if (per_stage)
        stage = [&](double, const motion::RigidBodyState& st, Loads& out) {
          const motion::AeroLoads a = aero(b, st);
          out.force = a.force_inertial;
          out.moment = a.moment_inertial;
        };
      else if (table)
        piece = [&](const MultibodyState& st, motion::ExternalLoads& out) {
          const motion::AeroLoads a = aero(b, st.main);
          out.main = {a.force_inertial, a.moment_inertial};
        };
      b.motion->step(t, t1, stage, piece);
      if (!b.motion->finite())
        throw RunError(
            fmt::format("body \"{}\": the motion is no longer finite (NaN or infinity) in the step from "
                        "t = {} s to {} s (step {})",
                        b.cfg->body.name, t, t1, m_step + 1));
    }
    ++m_step;
    for (std::size_t i = 0; i < m_bodies.size(); ++i) {
      BodyRun& b = m_bodies[i];
      double m = b.mach;
      const bool write = m_step % std::max(1L, m_cfg.telemetry_every) == 0 || m_step >= total;
      if (write) {
        sample(b, t1, &m);
      } else if (m_cfg.stop_below_mach >= 0.0) {
        const motion::AeroLoads a = aero(b, b.state().main);
        m = a.mach;
      } else if (i == 0) {
        m = mach_of(b);  // for the progress line between telemetry rows
      }
      b.mach = m;
      const double alt = b.integ().gravity().altitude(b.state().main.position);
      if (i == 0) {
        m_mach = m;
        m_altitude = alt;
      }
      check_stops(b, altitude_before[i], alt, m, t, t1);
    }
    // A stop between telemetry rows: the last row is still the state the run stopped at.
    if (!m_result.stop_reason.empty() && m_step % std::max(1L, m_cfg.telemetry_every) != 0 && m_step < total)
      for (BodyRun& b : m_bodies) sample(b, t1, nullptr);
  } catch (const WriteError&) {
    throw;
  } catch (const RunError& e) {
    // Back to the last good state (the start of this step), kept as the checkpoint it names.
    for (std::size_t i = 0; i < m_bodies.size(); ++i)
      m_bodies[i].motion->set(good[i].released, good[i].state, good[i].ejectors);
    m_step = step_before;
    m_failure = fmt::format("{}; the last good state (step {}, t = {} s) is kept in {}", e.what(), m_step, t,
                            trajectory_checkpoint_file(m_ctx.output_dir).string());
  }
}

// The stop conditions a body meets at the end of the step from t to t1 (altitude a0 at t, alt and Mach m
// at t1); the first met is the run's.
void Runner::check_stops(const BodyRun& b, double a0, double alt, double m, double t, double t1) {
  TrajectoryResult& result = m_result;
  if (m_cfg.stop_at_ground && alt <= 0.0 && result.stop_reason != "ground") {
    result.stop_reason = "ground";
    // The impact inside the step, by linear interpolation of the CG altitude.
    result.impact_time = a0 > alt ? t + m_cfg.dt * a0 / (a0 - alt) : t1;
    result.impact_speed = norm(b.state().main.velocity);
    result.stop_note = fmt::format(
        "stopped at the ground: body \"{}\" hit it at t = {:.6g} s (step {}) at {:.4g} m/s, Mach "
        "{:.4g}",
        b.cfg->body.name, result.impact_time, m_step, result.impact_speed, m);
    if (m_step <= 2 && m_cfg.atmosphere.release_altitude <= 0.0)
      result.stop_note +=
          "; the release altitude is 0 m: set [atmosphere] altitude to the height of the release";
  }
  if (m_cfg.stop_below_mach >= 0.0 && b.motion->released() && m < m_cfg.stop_below_mach &&
      result.stop_reason.empty()) {
    result.stop_reason = fmt::format("Mach below {}", m_cfg.stop_below_mach);
    result.stop_note =
        fmt::format("stopped: body \"{}\" fell below Mach {} (Mach {:.4g}) at t = {} s (step {})",
                    b.cfg->body.name, m_cfg.stop_below_mach, m, t1, m_step);
  }
}

// A restart: says what changed since the checkpoint; true, with the result set, when the run it continues
// is already finished (a restart of a finished run does nothing: no step, no file).
bool Runner::restart_finished() {
  const double dt = m_cfg.dt;
  for (const std::string& a : m_allowed) log::info("restart: changed since the checkpoint: {}", a);
  const std::string done = finished_reason();
  if (!done.empty()) {
    m_result.already_finished = true;
    m_result.steps = m_step;
    m_result.time = static_cast<double>(m_step) * dt;
    m_result.checkpoint = m_ctx.restart_from;
    m_result.stop_reason = "already finished";
    m_result.stop_note = fmt::format("already finished: {}; nothing to do", done);
    log::info("{}: {}", m_ctx.restart_from.string(), m_result.stop_note);
    return true;
  }
  log::info("restarting from {} at step {} (t = {} s)", m_ctx.restart_from.string(), m_step,
            static_cast<double>(m_step) * dt);
  return false;
}

TrajectoryResult Runner::run() {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  prepare();
  const double dt = m_cfg.dt;
  m_result.checkpoint = trajectory_checkpoint_file(m_ctx.output_dir);
  RunSchedule schedule;
  schedule.checkpoint_every = m_cfg.checkpoint_every;
  schedule.checkpoint_minutes = m_cfg.checkpoint_minutes;
  schedule.progress = ProgressAt::after_files;  // a step is reported once its checkpoint is written
  if (!m_ctx.restart_from.empty()) {
    if (restart_finished()) return m_result;
    schedule.restart = {m_ctx.restart_from, m_step};
  }
  const RunEnd end = run_loop(schedule, driver());
  if (end.interrupted_by != 0) {
    m_result.interrupted_by = end.interrupted_by;
    m_result.stop_reason = "interrupted";
    m_result.stop_note =
        fmt::format("interrupted by {} after step {} (t = {} s)", signal_name(end.interrupted_by), m_step,
                    static_cast<double>(m_step) * dt);
  }
  m_result.steps = m_step;
  m_result.time = static_cast<double>(m_step) * dt;
  log::info("trajectory: {} steps in {:.3f} s of wall time", m_step,
            std::chrono::duration<double>(clock::now() - t_start).count());
  return m_result;
}

RestartCheck check_restart(const TrajectoryConfig& config, const std::filesystem::path& checkpoint) {
  RunContext ctx;
  ctx.restart_from = checkpoint;
  Runner r(config, ctx);
  r.prepare();
  RestartCheck rc;
  rc.step = r.step();
  rc.allowed_changes = r.allowed_changes();
  rc.finished_note = r.finished_reason();
  rc.finished = !rc.finished_note.empty();
  return rc;
}

}  // namespace

TrajectoryResult run_trajectory(const TrajectoryConfig& config, const RunContext& context) {
  Runner r(config, context);
  return r.run();
}

RestartCheck check_trajectory_restart(const TrajectoryConfig& config,
                                      const std::filesystem::path& checkpoint) {
  return check_restart(config, checkpoint);
}

std::filesystem::path trajectory_checkpoint_file(const std::filesystem::path& output_dir) {
  return output_dir / "checkpoint.bin";
}

Vec3 free_stream_velocity(double speed, double alpha, double beta) {
  return speed * freestream_direction(alpha, beta);
}

std::string summarize(const TrajectoryConfig& c) {
  using constants::deg;
  std::string s = fmt::format("trajectory: dt {} s ({:.0f} steps), until {} s", c.dt,
                              std::ceil(c.end_time / c.dt), c.end_time);
  if (c.stop_at_ground) s += " or the ground";
  if (c.stop_below_mach >= 0.0) s += fmt::format(" or Mach below {}", c.stop_below_mach);
  s += '\n';
  s += fmt::format("  atmosphere {} at release altitude {:.1f} m; gravity {}\n", name_of(c.atmosphere.model),
                   c.atmosphere.release_altitude,
                   c.gravity.model == motion::GravityModel::constant
                       ? fmt::format("constant {} m/s^2", c.gravity.g0)
                       : fmt::format("inverse_square, mu {:.6g} m^3/s^2, planet radius {:.6g} m",
                                     c.gravity.mu, c.gravity.planet_radius));
  s += fmt::format("  free stream {:.2f} m/s (Mach {:.3f}), alpha {:.2f} deg, beta {:.2f} deg\n",
                   norm(c.air_velocity), c.mach, c.alpha / deg, c.beta / deg);
  for (const TrajectoryBody& b : c.bodies) {
    const Euler321 e = euler321_from_matrix(cfd_to_gandc * to_matrix(b.attitude) * cfd_to_gandc);
    s += fmt::format(
        "  body \"{}\": mass {:.3f} kg, CG ({:.4g}, {:.4g}, {:.4g}) m, released at {} s, "
        "yaw/pitch/roll {:.2f}/{:.2f}/{:.2f} deg\n",
        b.body.name, b.body.main.mass, b.body.cg.x, b.body.cg.y, b.body.cg.z, b.release_time, e.yaw / deg,
        e.pitch / deg, e.roll / deg);
    s += fmt::format(
        "    loads: {}\n",
        b.loads == LoadSource::none
            ? std::string("none (vacuum)")
            : fmt::format("aero table {} Mach x {} alpha points, S {:.4g} m^2, L {:.4g} m, "
                          "evaluated {}",
                          b.aero_table.mach.size(), b.aero_table.alpha_total.size(), b.aero_reference.area,
                          b.aero_reference.length,
                          b.aero_update == AeroUpdate::per_stage ? "every RK4 stage" : "once a step"));
    for (const motion::HingedComponent& h : b.body.components)
      s += fmt::format(
          "    component \"{}\": {} kg, {} hinge{}\n", h.name, h.mass.mass, name_of(h.mode),
          h.mode == motion::HingeMode::prescribed ? fmt::format(", {} cycle(s)", h.cycles.size()) : "");
    for (const motion::Ejector& ej : b.ejectors)
      s += fmt::format("    ejector \"{}\": force vs {}\n", ej.name, name_of(ej.table));
  }
  s += fmt::format("  telemetry in {} units every {} step(s)\n", name_of(c.units), c.telemetry_every);
  return s;
}

}  // namespace freeflight::coupling
