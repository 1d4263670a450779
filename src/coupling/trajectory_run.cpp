#include "coupling/trajectory_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"
#include "coupling/trajectory_checkpoint.hpp"
#include "motion/telemetry_frame.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {

namespace {

using motion::ExternalLoads;
using motion::Loads;
using motion::MultibodyState;

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const MultibodyState& s) {
  const Quat& q = s.main.attitude;
  if (!finite(s.main.position) || !finite(s.main.velocity) || !finite(s.main.omega)) return false;
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return false;
  for (const motion::ComponentState& c : s.components)
    if (!std::isfinite(c.angle) || !std::isfinite(c.rate)) return false;
  return true;
}

// Everything one body needs during the run.
struct BodyRun {
  const TrajectoryBody* cfg = nullptr;
  std::unique_ptr<motion::MultibodyIntegrator> integ;
  MultibodyState state;
  bool released = false;
  std::vector<motion::EjectorState> ejectors;
  motion::TelemetryFrame telemetry;
  TelemetryWriter writer;
  std::vector<double> hinge_angles;
  Vec3 release_cg;
  double mach = 0.0;  // at the last step that computed it (for the progress line between telemetry rows)
};

class Runner {
 public:
  Runner(const TrajectoryConfig& cfg, const RunContext& ctx) : m_cfg(cfg), m_ctx(ctx) {}
  TrajectoryResult run();

 private:
  void setup_body(const TrajectoryBody& b);
  motion::AtmosphereState air_at(const motion::GravityField& g, const Vec3& position) const;
  motion::AeroLoads aero(const BodyRun& b, const motion::RigidBodyState& s) const;
  Loads body_loads(const BodyRun& b, const motion::RigidBodyState& s, double t, bool with_aero,
                   motion::AeroLoads* aero_out = nullptr) const;
  void advance(BodyRun& b, double t0, double t1);
  void release(BodyRun& b, double t);
  void sample(BodyRun& b, double t, double* mach_out);
  double mach_of(const BodyRun& b) const;
  void checkpoint(long step) const;
  void restore();

  const TrajectoryConfig& m_cfg;
  const RunContext& m_ctx;
  std::vector<BodyRun> m_bodies;
  long m_step = 0;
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
  in.air = air_at(b.integ->gravity(), s.position);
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
  if (b.released) {
    for (std::size_t e = 0; e < b.cfg->ejectors.size(); ++e) {
      const Loads le = motion::ejector_loads(b.cfg->ejectors[e], b.ejectors[e], s, b.cfg->body.cg,
                                             t - b.cfg->release_time);
      l.force += le.force;
      l.moment += le.moment;
    }
  }
  return l;
}

void Runner::setup_body(const TrajectoryBody& tb) {
  BodyRun b;
  b.cfg = &tb;
  motion::RigidBodyState main;
  main.attitude = normalized(tb.attitude);
  main.position = tb.origin + rotate(main.attitude, tb.body.cg);
  b.release_cg = main.position;
  motion::GravityField g{m_cfg.gravity, m_cfg.atmosphere.release_altitude,
                         m_bodies.empty() ? main.position.y : m_bodies.front().release_cg.y};
  b.integ = std::make_unique<motion::MultibodyIntegrator>(tb.body, g);
  b.state = motion::initial_state(tb.body, main, 0.0);
  b.ejectors.assign(tb.ejectors.size(), motion::EjectorState{});
  motion::TelemetryReference ref;
  ref.release_position_inertial = main.position;
  ref.release_altitude = g.altitude(main.position);
  if (tb.loads == LoadSource::aero_table) {
    ref.area = tb.aero_reference.area;
    ref.length = tb.aero_reference.length;
  }
  b.telemetry = motion::TelemetryFrame(ref);
  b.hinge_angles.assign(tb.body.components.size(), 0.0);
  m_bodies.push_back(std::move(b));
}

void Runner::release(BodyRun& b, double t) {
  b.released = true;
  b.state.main.velocity = b.cfg->velocity;
  b.state.main.omega = b.cfg->omega;
  for (std::size_t e = 0; e < b.ejectors.size(); ++e)
    b.ejectors[e] = motion::start_ejector(b.cfg->ejectors[e], b.state.main, b.cfg->body.cg);
  (void)t;
}

// One piece of a step with no release or ejector end time inside it.
void Runner::advance(BodyRun& b, double t0, double t1) {
  const bool held = !b.released;
  // While held the carriage takes every load: the aerodynamics need not be evaluated.
  const bool table = b.cfg->loads == LoadSource::aero_table && !held;
  const bool per_stage = table && b.cfg->aero_update == AeroUpdate::per_stage;
  Loads frozen{};
  if (table && !per_stage) {
    const motion::AeroLoads a = aero(b, b.state.main);
    frozen = {a.force_inertial, a.moment_inertial};
  }
  b.integ->step(
      b.state, t0, t1 - t0,
      [&](double t, const MultibodyState& s, ExternalLoads& out) {
        out.main = body_loads(b, s.main, t, per_stage);
        out.main.force += frozen.force;
        out.main.moment += frozen.moment;
      },
      held);
  if (b.released)
    for (std::size_t e = 0; e < b.ejectors.size(); ++e)
      motion::update_ejector(b.cfg->ejectors[e], b.ejectors[e], b.state.main, b.cfg->body.cg,
                             t1 - b.cfg->release_time);
}

void Runner::sample(BodyRun& b, double t, double* mach_out) {
  motion::AeroLoads a;
  const Loads l = body_loads(b, b.state.main, t, true, &a);
  motion::TelemetryInput in;
  in.time = t;
  in.position_inertial = b.state.main.position;
  in.velocity_inertial = b.state.main.velocity;
  in.attitude = b.state.main.attitude;
  in.omega_body = b.state.main.omega;
  in.force_inertial = l.force;
  in.moment_inertial = l.moment;
  in.air_velocity_inertial = m_cfg.air_velocity;
  in.air = air_at(b.integ->gravity(), b.state.main.position);
  const motion::TelemetrySample s = b.telemetry.sample(in);
  if (mach_out) *mach_out = s.mach;
  for (std::size_t j = 0; j < b.hinge_angles.size(); ++j) b.hinge_angles[j] = b.state.components[j].angle;
  if (parallel::is_root()) b.writer.write(s, b.hinge_angles);
}

// The Mach number the telemetry would show now (speed relative to the air), without writing a row.
double Runner::mach_of(const BodyRun& b) const {
  const motion::AtmosphereState air = air_at(b.integ->gravity(), b.state.main.position);
  return norm(b.state.main.velocity - m_cfg.air_velocity) / air.speed_of_sound;
}

void Runner::checkpoint(long step) const {
  TrajectoryCheckpoint c;
  c.step = step;
  c.dt = m_cfg.dt;
  for (const BodyRun& b : m_bodies)
    c.bodies.push_back({b.cfg->body.name, b.released, b.state, b.ejectors, b.telemetry.last_roll()});
  // Every rank integrates the same motion; rank 0 alone writes, and a failure to write stops them all.
  parallel::collectively([&] {
    if (parallel::is_root()) write_trajectory_checkpoint(trajectory_checkpoint_file(m_ctx.output_dir), c);
  });
}

void Runner::restore() {
  const TrajectoryCheckpoint c = read_trajectory_checkpoint(m_ctx.restart_from);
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
    if (cb.state.components.size() != b.state.components.size() || cb.ejectors.size() != b.ejectors.size())
      throw mismatch(fmt::format("body \"{}\" has other components or ejectors", cb.name));
    b.released = cb.released;
    b.state = cb.state;
    b.ejectors = cb.ejectors;
    b.telemetry.resume(cb.last_roll);
  }
  m_step = c.step;
}

TrajectoryResult Runner::run() {
  if (m_cfg.bodies.empty()) throw InputError("trajectory: no body to fly");
  if (!(m_cfg.dt > 0.0)) throw InputError("trajectory: the time step must be positive");
  m_bodies.reserve(m_cfg.bodies.size());
  for (const TrajectoryBody& b : m_cfg.bodies) setup_body(b);
  const bool restart = !m_ctx.restart_from.empty();
  if (restart) parallel::collectively([&] { restore(); });
  const double dt = m_cfg.dt;

  // The telemetry files are rank 0's (every rank samples, so all take the same stop decisions).
  parallel::collectively([&] {
    for (BodyRun& b : m_bodies) {
      std::vector<std::string> hinges;
      for (const motion::HingedComponent& c : b.cfg->body.components) hinges.push_back(c.name);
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
          b.writer = TelemetryWriter::resume(file, m_cfg.units, hinges, static_cast<double>(m_step) * dt);
        }
      } else {
        if (parallel::is_root()) b.writer = TelemetryWriter(file, m_cfg.units, hinges);
        sample(b, 0.0, nullptr);
      }
    }
  });
  const long total = static_cast<long>(std::ceil(m_cfg.end_time / dt - 1e-9));
  TrajectoryResult result;
  while (true) {
    const double t = static_cast<double>(m_step) * dt;
    if (m_step >= total) {
      result.stop_reason = "end time";
      break;
    }
    const double t1 = static_cast<double>(m_step + 1) * dt;
    for (BodyRun& b : m_bodies) {
      const MultibodyState good = b.state;
      // Split the step at release and at the ejectors' end times, where the loads jump.
      std::vector<double> cuts;
      const double tr = b.cfg->release_time;
      if (!b.released && tr > t && tr < t1) cuts.push_back(tr);
      for (const motion::Ejector& e : b.cfg->ejectors) {
        const double te = tr + e.end_time;
        if (std::isfinite(te) && te > t && te < t1) cuts.push_back(te);
      }
      std::sort(cuts.begin(), cuts.end());
      cuts.push_back(t1);
      double ta = t;
      for (const double tb : cuts) {
        if (!b.released && tr <= ta) release(b, ta);
        advance(b, ta, tb);
        ta = tb;
      }
      if (!b.released && tr <= t1) release(b, t1);
      if (!finite(b.state)) {
        b.state = good;
        checkpoint(m_step);
        throw RunError(fmt::format(
            "body \"{}\": the motion is no longer finite (NaN or infinity) in the step from "
            "t = {} s to {} s (step {}); the last good state is in {}",
            b.cfg->body.name, t, t1, m_step + 1, trajectory_checkpoint_file(m_ctx.output_dir).string()));
      }
    }
    ++m_step;
    double mach = 0.0, altitude = 0.0;
    bool any_released = false;
    for (BodyRun& b : m_bodies) {
      double m = b.mach;
      const bool write = m_step % std::max(1L, m_cfg.telemetry_every) == 0 || m_step >= total;
      if (write) {
        sample(b, t1, &m);
      } else if (m_cfg.stop_below_mach >= 0.0) {
        const motion::AeroLoads a = aero(b, b.state.main);
        m = a.mach;
      } else if (&b == &m_bodies.front()) {
        m = mach_of(b);  // for the progress line between telemetry rows
      }
      b.mach = m;
      if (&b == &m_bodies.front()) {
        mach = m;
        altitude = b.integ->gravity().altitude(b.state.main.position);
      }
      any_released = any_released || b.released;
      if (m_cfg.stop_at_ground && b.integ->gravity().altitude(b.state.main.position) <= 0.0)
        result.stop_reason = "ground";
      if (m_cfg.stop_below_mach >= 0.0 && b.released && m < m_cfg.stop_below_mach)
        result.stop_reason = fmt::format("Mach below {}", m_cfg.stop_below_mach);
    }
    // A stop between telemetry rows: the last row is still the state the run stopped at.
    if (!result.stop_reason.empty() && m_step % std::max(1L, m_cfg.telemetry_every) != 0 && m_step < total)
      for (BodyRun& b : m_bodies) sample(b, t1, nullptr);
    if (m_cfg.checkpoint_every > 0 && m_step % m_cfg.checkpoint_every == 0) checkpoint(m_step);
    ProgressInfo p;
    p.step = m_step;
    p.total_steps = total;
    p.time = t1;
    p.end_time = m_cfg.end_time;
    p.note = fmt::format("Mach {:.3f}  alt {:.0f} m", mach, altitude);
    m_ctx.progress(p);
    if (!result.stop_reason.empty()) break;
  }
  for (BodyRun& b : m_bodies) b.writer.flush();
  checkpoint(m_step);
  result.steps = m_step;
  result.time = static_cast<double>(m_step) * dt;
  return result;
}

}  // namespace

TrajectoryResult run_trajectory(const TrajectoryConfig& config, const RunContext& context) {
  Runner r(config, context);
  return r.run();
}

std::filesystem::path trajectory_checkpoint_file(const std::filesystem::path& output_dir) {
  return output_dir / "checkpoint.bin";
}

Vec3 free_stream_velocity(double speed, double alpha, double beta) {
  return {speed * std::cos(alpha) * std::cos(beta), speed * std::sin(alpha) * std::cos(beta),
          speed * std::sin(beta)};
}

std::string summarize(const TrajectoryConfig& c) {
  using constants::deg;
  std::string s = fmt::format("trajectory: dt {} s, until {} s", c.dt, c.end_time);
  if (c.stop_at_ground) s += " or the ground";
  if (c.stop_below_mach >= 0.0) s += fmt::format(" or Mach below {}", c.stop_below_mach);
  s += '\n';
  s += fmt::format("  atmosphere {} at release altitude {:.1f} m; gravity {}\n",
                   c.atmosphere.model == motion::AtmosphereModel::us1976 ? "US 1976" : "constant",
                   c.atmosphere.release_altitude,
                   c.gravity.model == motion::GravityModel::constant
                       ? fmt::format("constant {} m/s^2", c.gravity.g0)
                       : std::string("inverse-square"));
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
          "    component \"{}\": {} kg, {} hinge{}\n", h.name, h.mass.mass,
          h.mode == motion::HingeMode::free ? "free" : "prescribed",
          h.mode == motion::HingeMode::prescribed ? fmt::format(", {} cycle(s)", h.cycles.size()) : "");
    for (const motion::Ejector& ej : b.ejectors)
      s += fmt::format("    ejector \"{}\": force vs {}\n", ej.name,
                       ej.table == motion::EjectorTable::force_vs_stroke ? "stroke" : "time");
  }
  s += fmt::format("  telemetry in {} units every {} step(s)\n",
                   c.units == TelemetryUnits::si ? "SI" : "imperial", c.telemetry_every);
  return s;
}

}  // namespace freeflight::coupling
