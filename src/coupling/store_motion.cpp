#include "coupling/store_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace freeflight::coupling {

namespace {
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

StoreMotion::StoreMotion(const TrajectoryBody& cfg, const motion::GravityField& gravity) : m_cfg(&cfg) {
  motion::RigidBodyState main;
  main.attitude = normalized(cfg.attitude);
  main.position = cfg.origin + rotate(main.attitude, cfg.body.cg);
  m_release_cg = main.position;
  m_integ = std::make_unique<motion::MultibodyIntegrator>(cfg.body, gravity);
  m_state = motion::initial_state(cfg.body, main, 0.0);
  m_ejectors.assign(cfg.ejectors.size(), motion::EjectorState{});
  m_frozen = m_integ->zero_loads();
}

void StoreMotion::set(bool released, const motion::MultibodyState& s,
                      const std::vector<motion::EjectorState>& ejectors) {
  m_released = released;
  m_state = s;
  m_ejectors = ejectors;
}

void StoreMotion::release() {
  m_released = true;
  m_state.main.velocity = m_cfg->velocity;
  m_state.main.omega = m_cfg->omega;
  for (std::size_t e = 0; e < m_ejectors.size(); ++e)
    m_ejectors[e] = motion::start_ejector(m_cfg->ejectors[e], m_state.main, m_cfg->body.cg);
}

void StoreMotion::add_ejector_loads(const motion::RigidBodyState& s, double t, motion::Loads& l) const {
  if (!m_released) return;
  for (std::size_t e = 0; e < m_cfg->ejectors.size(); ++e) {
    const motion::Loads le =
        motion::ejector_loads(m_cfg->ejectors[e], m_ejectors[e], s, m_cfg->body.cg, t - m_cfg->release_time);
    l.force += le.force;
    l.moment += le.moment;
  }
}

EjectorTelemetry StoreMotion::ejector_telemetry(std::size_t e, double t) const {
  EjectorTelemetry out;
  if (!m_released) return out;
  const motion::Ejector& ej = m_cfg->ejectors[e];
  motion::EjectorState es = m_ejectors[e];
  // The segment of the state reached (a time table: of the time since release).
  motion::begin_ejector_piece(ej, es, m_state.main, m_cfg->body.cg, t - m_cfg->release_time);
  out.force = motion::ejector_force(ej, es, m_state.main, m_cfg->body.cg, t - m_cfg->release_time);
  out.stroke = motion::ejector_stroke(ej, es, m_state.main, m_cfg->body.cg);
  out.phase = es.active ? motion::EjectorPhase::pushing : motion::EjectorPhase::ended;
  return out;
}

motion::TelemetryInput StoreMotion::telemetry_input(double t, const motion::Loads& l,
                                                    const Vec3& air_velocity,
                                                    const motion::AtmosphereState& air) const {
  motion::TelemetryInput in;
  in.time = t;
  in.position_inertial = m_state.main.position;
  in.velocity_inertial = m_state.main.velocity;
  in.attitude = m_state.main.attitude;
  in.omega_body = m_state.main.omega;
  in.force_inertial = l.force;
  in.moment_inertial = l.moment;
  in.air_velocity_inertial = air_velocity;
  in.air = air;
  return in;
}

bool StoreMotion::finite() const {
  const motion::MultibodyState& s = m_state;
  const Quat& q = s.main.attitude;
  if (!coupling::finite(s.main.position) || !coupling::finite(s.main.velocity) ||
      !coupling::finite(s.main.omega))
    return false;
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return false;
  for (const motion::ComponentState& c : s.components)
    if (!std::isfinite(c.angle) || !std::isfinite(c.rate)) return false;
  return true;
}

void StoreMotion::step(double t, double t1, const StageLoads& stage, const PieceLoads& piece) {
  // Split the step at release and at the ejectors' time breaks, where the loads jump or have a corner.
  std::vector<double> cuts;
  const double tr = m_cfg->release_time;
  if (!m_released && tr > t && tr < t1) cuts.push_back(tr);
  for (const motion::Ejector& e : m_cfg->ejectors)
    for (const double break_time : motion::ejector_time_breaks(e))
      if (tr + break_time > t && tr + break_time < t1) cuts.push_back(tr + break_time);
  std::sort(cuts.begin(), cuts.end());
  cuts.push_back(t1);
  double ta = t;
  for (const double tb : cuts) {
    if (!m_released && tr <= ta) release();
    advance(ta, tb, stage, piece);
    ta = tb;
  }
  if (!m_released && tr <= t1) release();
}

// One piece of a step with no release or ejector time break inside it. A stroke level that an ejector
// reaches inside it (a corner or the end of its force, motion/ejector.hpp) is located by bisection on
// trial RK4 steps from the piece's start and the piece is split there, so that every RK4 step sees one
// smooth force and the impulse keeps the integrator's fourth order.
void StoreMotion::advance(double t0, double t1, const StageLoads& stage, const PieceLoads& piece) {
  const bool held = !m_released;
  const std::vector<motion::Ejector>& ejectors = m_cfg->ejectors;
  const Vec3& cg = m_cfg->body.cg;
  const double tr = m_cfg->release_time;
  std::vector<double> next_level(ejectors.size());
  double ta = t0;
  while (ta < t1) {
    // While held the carriage takes every load: the frozen loads need not be evaluated.
    for (motion::Loads& l : m_frozen.components) l = {};
    m_frozen.main = {};
    if (piece && !held) piece(m_state, m_frozen);
    const auto step_to = [&](motion::MultibodyState& s, double tb) {
      m_integ->step(
          s, ta, tb - ta,
          [&](double tt, const motion::MultibodyState& st, motion::ExternalLoads& out) {
            out.main = {};
            if (stage && !held) stage(tt, st.main, out.main);
            add_ejector_loads(st.main, tt, out.main);
            out.main.force += m_frozen.main.force;
            out.main.moment += m_frozen.main.moment;
            for (std::size_t c = 0; c < out.components.size(); ++c)
              out.components[c] = m_frozen.components[c];
          },
          held);
    };
    // The next stroke level of each pushing ejector (infinite when none is ahead).
    bool watch = false;
    for (std::size_t e = 0; e < ejectors.size(); ++e) {
      next_level[e] = std::numeric_limits<double>::infinity();
      if (!m_released || !m_ejectors[e].active) continue;
      motion::begin_ejector_piece(ejectors[e], m_ejectors[e], m_state.main, cg, 0.5 * (ta + t1) - tr);
      const double x = motion::ejector_stroke(ejectors[e], m_ejectors[e], m_state.main, cg);
      for (double level : motion::ejector_stroke_levels(ejectors[e]))
        if (level > x) {
          next_level[e] = level;
          watch = true;
          break;
        }
    }
    const auto reached = [&](const motion::MultibodyState& s) {
      for (std::size_t e = 0; e < ejectors.size(); ++e)
        if (std::isfinite(next_level[e]) &&
            motion::ejector_stroke(ejectors[e], m_ejectors[e], s.main, cg) >= next_level[e])
          return true;
      return false;
    };
    double tb = t1;
    if (!watch) {
      step_to(m_state, t1);  // no stroke event can lie ahead: no trial step, no state copy
    } else {
      motion::MultibodyState end = m_state;
      step_to(end, t1);
      if (reached(end)) {
        // The earliest time a level is reached, to a round-off fraction of the step: the state kept is the
        // one at or just past it, so the next piece starts in the next segment.
        double lo = ta;
        for (int it = 0; it < 100 && tb - lo > 1e-13 * (t1 - t0); ++it) {
          const double mid = 0.5 * (lo + tb);
          motion::MultibodyState s = m_state;
          step_to(s, mid);
          if (reached(s)) {
            tb = mid;
            end = s;
          } else {
            lo = mid;
          }
        }
      }
      m_state = end;
    }
    ta = tb;
    if (m_released)
      for (std::size_t e = 0; e < ejectors.size(); ++e)
        motion::update_ejector(ejectors[e], m_ejectors[e], m_state.main, cg, ta - tr);
  }
}

}  // namespace freeflight::coupling
