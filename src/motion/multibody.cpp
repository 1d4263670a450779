#include "motion/multibody.hpp"

#include <algorithm>
#include <cmath>

namespace freeflight::motion {

namespace {

// In-place Cholesky factorisation and solve of the n x n SPD matrix a (row-major), rhs overwritten by x.
void cholesky_solve(double* a, double* b, int n) {
  for (int j = 0; j < n; ++j) {
    double d = a[j * n + j];
    for (int k = 0; k < j; ++k) d -= a[j * n + k] * a[j * n + k];
    const double ljj = std::sqrt(d);  // d > 0: the mass matrix of a physical system is positive definite
    a[j * n + j] = ljj;
    for (int i = j + 1; i < n; ++i) {
      double v = a[i * n + j];
      for (int k = 0; k < j; ++k) v -= a[i * n + k] * a[j * n + k];
      a[i * n + j] = v / ljj;
    }
  }
  for (int i = 0; i < n; ++i) {
    double v = b[i];
    for (int k = 0; k < i; ++k) v -= a[i * n + k] * b[k];
    b[i] = v / a[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double v = b[i];
    for (int k = i + 1; k < n; ++k) v -= a[k * n + i] * b[k];
    b[i] = v / a[i * n + i];
  }
}

// Geometry of component j at hinge angle `angle` in main-body axes.
struct Geometry {
  Mat3 rotation;  // hinge rotation
  Vec3 r;         // CG, main-body frame
  Mat3 inertia;   // about its CG, main-body axes
};

Geometry geometry(const HingedComponent& c, const Vec3& cg0, const Mat3& inertia0, double angle) {
  const RigidTransform h = hinge_transform(c, angle);
  return {h.R, h.apply(cg0), h.R * inertia0 * transpose(h.R)};
}

Mat3 inertia_in_main_axes(const HingedComponent& c) {
  return c.mount.R * c.mass.inertia * transpose(c.mount.R);
}

// Hinge angle, rate and acceleration of component c now: from its prescribed profile, or from its state
// (a free hinge's acceleration is an unknown of the system, left 0 here).
struct HingeMotion {
  double angle, rate, accel;
};
HingeMotion hinge_motion(const HingedComponent& c, const ComponentState& cs, double t, double phase_time) {
  if (c.mode != HingeMode::prescribed) return {cs.angle, cs.rate, 0.0};
  const HingeKinematics k = prescribed_kinematics(c.cycles, t, phase_time);
  return {c.initial_angle + k.angle, k.rate, k.acceleration};
}

}  // namespace

ComponentPose component_pose(const HingedComponent& c, double angle) {
  const Geometry g = geometry(c, c.mount.apply(c.cg), inertia_in_main_axes(c), angle);
  return {g.r, g.inertia};
}

void apply_prescribed(const MultibodyDefinition& def, double t, MultibodyState& s) {
  for (std::size_t j = 0; j < def.components.size(); ++j) {
    const HingedComponent& c = def.components[j];
    if (c.mode != HingeMode::prescribed) continue;
    const HingeKinematics k = prescribed_kinematics(c.cycles, t);
    s.components[j] = {c.initial_angle + k.angle, k.rate};
  }
}

MultibodyState initial_state(const MultibodyDefinition& def, const RigidBodyState& main, double t) {
  MultibodyState s;
  s.main = main;
  for (const HingedComponent& c : def.components) s.components.push_back({c.initial_angle, 0.0});
  apply_prescribed(def, t, s);
  return s;
}

SystemMomentum system_momentum(const MultibodyDefinition& def, const MultibodyState& s) {
  const Quat q = normalized(s.main.attitude);
  const Mat3 r = to_matrix(q);
  const Vec3 w = s.main.omega;
  SystemMomentum out;
  // Sums of m x, m v, and the bodies' own spins; then the transfer to the system CG.
  Vec3 mx = def.main.mass * s.main.position, mv = def.main.mass * s.main.velocity;
  Vec3 spin = r * (def.main.inertia * w);
  Vec3 x_cross_mv = cross(s.main.position, def.main.mass * s.main.velocity);
  double m = def.main.mass;
  for (std::size_t j = 0; j < def.components.size(); ++j) {
    const HingedComponent& c = def.components[j];
    const ComponentPose p = component_pose(c, s.components[j].angle);
    const Vec3 rho = p.cg - def.cg;
    const Vec3 x = s.main.position + r * rho;
    const Vec3 v = s.main.velocity +
                   r * (cross(w, rho) + s.components[j].rate * cross(c.hinge_axis, p.cg - c.hinge_point));
    const double mj = c.mass.mass;
    m += mj;
    mx += mj * x;
    mv += mj * v;
    x_cross_mv += cross(x, mj * v);
    spin += r * (p.inertia * (w + s.components[j].rate * c.hinge_axis));
  }
  out.mass = m;
  out.cg = mx / m;
  out.cg_velocity = mv / m;
  out.linear = mv;
  // Sum (x_k - x_c) x m_k v_k = sum x_k x m_k v_k - x_c x P.
  out.angular = x_cross_mv - cross(out.cg, mv) + spin;
  return out;
}

MultibodyIntegrator::MultibodyIntegrator(MultibodyDefinition def, GravityField gravity)
    : m_def(std::move(def)), m_gravity(gravity) {
  for (const HingedComponent& c : m_def.components) {
    append_breakpoints(c.cycles, m_breakpoints);
    m_inertia0.push_back(inertia_in_main_axes(c));
    m_cg0.push_back(c.mount.apply(c.cg));
    m_free_index.push_back(c.mode == HingeMode::free ? m_size++ : -1);
  }
  std::sort(m_breakpoints.begin(), m_breakpoints.end());
  m_breakpoints.erase(std::unique(m_breakpoints.begin(), m_breakpoints.end()), m_breakpoints.end());
  m_matrix.assign(static_cast<std::size_t>(m_size * m_size), 0.0);
  m_rhs.assign(static_cast<std::size_t>(m_size), 0.0);
  const std::size_t n = m_def.components.size();
  for (MultibodyRate& k : m_k) k.components.assign(n, {});
  m_stage.components.assign(n, {});
  m_loads = zero_loads();
}

ExternalLoads MultibodyIntegrator::zero_loads() const {
  ExternalLoads l;
  l.components.assign(m_def.components.size(), Loads{});
  return l;
}

void MultibodyIntegrator::copy_loads(const ExternalLoads& from, ExternalLoads& to) {
  to.main = from.main;
  for (std::size_t j = 0; j < to.components.size() && j < from.components.size(); ++j)
    to.components[j] = from.components[j];
}

void MultibodyIntegrator::evaluate_in_phase(double t, double phase_time, const MultibodyState& s,
                                            const ExternalLoads& loads, bool held, MultibodyRate& out,
                                            HingeReaction* reactions) {
  const int n = m_size;
  double* a = m_matrix.data();
  double* b = m_rhs.data();
  std::fill(m_matrix.begin(), m_matrix.end(), 0.0);
  std::fill(m_rhs.begin(), m_rhs.end(), 0.0);

  const Quat q = normalized(s.main.attitude);
  const Mat3 r = to_matrix(q), rt = transpose(r);
  const Vec3 w = s.main.omega;
  const Vec3 g = rt * m_gravity.acceleration(s.main.position);  // gravity in main-body axes
  const double ms = m_def.main.mass;
  const Mat3& js = m_def.main.inertia;

  // Kane's equations in main-body axes; unknowns x = (a_s [body axes], w_dot, free hinge accelerations).
  // Velocity of component j's CG: v_s + w x rho_j + rate_j u_j with u_j = axis x (r_j - hinge point);
  // its angular velocity w + rate_j axis. Rows: translation (sum of m a = sum F), rotation about the main
  // CG (sum rho x m a + H_dot = sum rho x F + M), and one per free hinge (partial velocities u_j, axis).
  Mat3 maa = Mat3::identity() * ms, maw{}, mww = js;
  Vec3 force = rt * loads.main.force + ms * g;
  Vec3 moment = rt * loads.main.moment - cross(w, js * w);
  for (std::size_t j = 0; j < m_def.components.size(); ++j) {
    const HingedComponent& c = m_def.components[j];
    const double mj = c.mass.mass;
    const Vec3& ax = c.hinge_axis;
    const auto [angle, rate, accel] = hinge_motion(c, s.components[j], t, phase_time);
    const Geometry geo = geometry(c, m_cg0[j], m_inertia0[j], angle);
    const Vec3 d = geo.r - c.hinge_point;
    const Vec3 rho = geo.r - m_def.cg;
    const Vec3 u = cross(ax, d);
    const Vec3 wj = w + rate * ax;
    const Mat3& jj = geo.inertia;
    // Known parts of the component's CG acceleration and angular acceleration (prescribed hinge
    // acceleration included; free ones are unknowns).
    const Vec3 bias =
        cross(w, cross(w, rho)) + 2.0 * rate * cross(w, u) + rate * rate * cross(ax, u) + accel * u;
    const Vec3 beta = rate * cross(w, ax) + accel * ax;
    const Vec3 gyro = cross(wj, jj * wj);
    const Vec3 fj = rt * loads.components[j].force + mj * g;
    const Vec3 mjm = rt * loads.components[j].moment;
    const Mat3 sk = Mat3::skew(rho);
    maa = maa + Mat3::identity() * mj;
    maw = maw - sk * mj;
    mww = mww + jj - sk * sk * mj;
    force += fj - mj * bias;
    moment += cross(rho, fj) + mjm - mj * cross(rho, bias) - jj * beta - gyro;
    const int f = m_free_index[j];
    if (f >= 0) {
      const Vec3 cw = mj * cross(rho, u) + jj * ax;
      for (int i = 0; i < 3; ++i) {
        a[f * n + i] = a[i * n + f] = mj * u[i];
        a[f * n + 3 + i] = a[(3 + i) * n + f] = cw[i];
      }
      a[f * n + f] = mj * dot(u, u) + dot(ax, jj * ax);
      b[f] = dot(u, fj) + dot(ax, mjm) + free_hinge_moment(c.free, angle, rate) - mj * dot(u, bias) -
             dot(ax, jj * beta + gyro);
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      a[i * n + k] = maa(i, k);
      a[i * n + 3 + k] = maw(i, k);
      a[(3 + i) * n + k] = maw(k, i);
      a[(3 + i) * n + 3 + k] = mww(i, k);
    }
    b[i] = force[i];
    b[3 + i] = moment[i];
  }
  if (held) {
    // The carriage holds the main body: its accelerations are zero, so its rows become identities and the
    // free hinges see a fixed base.
    for (int i = 0; i < 6; ++i) {
      for (int k = 0; k < n; ++k) a[i * n + k] = a[k * n + i] = 0.0;
      a[i * n + i] = 1.0;
      b[i] = 0.0;
    }
  }
  cholesky_solve(a, b, n);
  const Vec3 acc_body{b[0], b[1], b[2]}, wdot{b[3], b[4], b[5]};

  if (held) {
    out.main = {Vec3{}, Vec3{}, Quat{0.0, 0.0, 0.0, 0.0}, Vec3{}};
  } else {
    out.main.velocity = s.main.velocity;
    out.main.acceleration = r * acc_body;
    out.main.attitude = quat_derivative(s.main.attitude, w);
    out.main.omega = wdot;
  }
  for (std::size_t j = 0; j < m_def.components.size(); ++j) {
    const int f = m_free_index[j];
    out.components[j] = f >= 0 ? ComponentState{s.components[j].rate, b[f]} : ComponentState{0.0, 0.0};
  }

  if (reactions) {
    for (std::size_t j = 0; j < m_def.components.size(); ++j) {
      const HingedComponent& c = m_def.components[j];
      const double mj = c.mass.mass;
      const Vec3& ax = c.hinge_axis;
      auto [angle, rate, accel] = hinge_motion(c, s.components[j], t, phase_time);
      if (c.mode != HingeMode::prescribed) accel = b[m_free_index[j]];
      const Geometry geo = geometry(c, m_cg0[j], m_inertia0[j], angle);
      const Vec3 d = geo.r - c.hinge_point, rho = geo.r - m_def.cg, u = cross(ax, d);
      const Vec3 wj = w + rate * ax;
      const Vec3 acc = acc_body + cross(wdot, rho) + cross(w, cross(w, rho)) + 2.0 * rate * cross(w, u) +
                       rate * rate * cross(ax, u) + accel * u;
      const Vec3 alpha = wdot + accel * ax + rate * cross(w, ax);
      const Vec3 hdot = geo.inertia * alpha + cross(wj, geo.inertia * wj);
      const Vec3 fj = rt * loads.components[j].force + mj * g;
      const Vec3 mjm = rt * loads.components[j].moment;
      const Vec3 force_on = mj * acc - fj;
      reactions[j] = {force_on, hdot - mjm + cross(d, force_on)};
    }
  }
}

void MultibodyIntegrator::stage_state(const MultibodyState& s, const MultibodyRate& k, double h,
                                      MultibodyState& out) const {
  out.main.position = s.main.position + k.main.velocity * h;
  out.main.velocity = s.main.velocity + k.main.acceleration * h;
  out.main.attitude = s.main.attitude + k.main.attitude * h;
  out.main.omega = s.main.omega + k.main.omega * h;
  for (std::size_t j = 0; j < s.components.size(); ++j)
    out.components[j] = {s.components[j].angle + k.components[j].angle * h,
                         s.components[j].rate + k.components[j].rate * h};
}

void MultibodyIntegrator::finish_step(MultibodyState& s, double t_end, double h) {
  const double w = h / 6.0;
  const auto sum3 = [&](auto get) {
    return (get(m_k[0]) + 2.0 * get(m_k[1]) + 2.0 * get(m_k[2]) + get(m_k[3])) * w;
  };
  s.main.position += sum3([](const MultibodyRate& k) { return k.main.velocity; });
  s.main.velocity += sum3([](const MultibodyRate& k) { return k.main.acceleration; });
  s.main.omega += sum3([](const MultibodyRate& k) { return k.main.omega; });
  const Quat dq = (m_k[0].main.attitude + m_k[1].main.attitude * 2.0 + m_k[2].main.attitude * 2.0 +
                   m_k[3].main.attitude) *
                  w;
  s.main.attitude = normalized(s.main.attitude + dq);
  for (std::size_t j = 0; j < s.components.size(); ++j) {
    if (m_free_index[j] < 0) continue;
    double da = 0, dr = 0;
    const double c[4] = {1, 2, 2, 1};
    for (int i = 0; i < 4; ++i) {
      da += c[i] * m_k[i].components[j].angle;
      dr += c[i] * m_k[i].components[j].rate;
    }
    s.components[j].angle += da * w;
    s.components[j].rate += dr * w;
  }
  apply_prescribed(m_def, t_end, s);
}

}  // namespace freeflight::motion
