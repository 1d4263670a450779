#include "motion/state_io.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace freeflight::motion {

static_assert(std::endian::native == std::endian::little, "checkpoints are written little-endian");

void BinaryWriter::put(double v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  m_bytes.append(b, sizeof v);
}
void BinaryWriter::put(std::int64_t v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  m_bytes.append(b, sizeof v);
}
void BinaryWriter::put(std::string_view s) {
  put(static_cast<std::int64_t>(s.size()));
  m_bytes.append(s);
}

void BinaryReader::take(void* out, std::size_t n) {
  if (m_pos + n > m_bytes.size()) throw std::runtime_error("truncated checkpoint data");
  std::memcpy(out, m_bytes.data() + m_pos, n);
  m_pos += n;
}
double BinaryReader::get_double() {
  double v;
  take(&v, sizeof v);
  return v;
}
std::int64_t BinaryReader::get_int() {
  std::int64_t v;
  take(&v, sizeof v);
  return v;
}
Vec3 BinaryReader::get_vec3() {
  Vec3 v;
  v.x = get_double();
  v.y = get_double();
  v.z = get_double();
  return v;
}
Quat BinaryReader::get_quat() {
  Quat q;
  q.w = get_double();
  q.x = get_double();
  q.y = get_double();
  q.z = get_double();
  return q;
}
std::string BinaryReader::get_string() {
  const std::int64_t n = get_int();
  if (n < 0 || m_pos + static_cast<std::size_t>(n) > m_bytes.size())
    throw std::runtime_error("truncated checkpoint data");
  std::string s(m_bytes.substr(m_pos, static_cast<std::size_t>(n)));
  m_pos += static_cast<std::size_t>(n);
  return s;
}

void write_state(BinaryWriter& w, const RigidBodyState& s) {
  w.put(s.position);
  w.put(s.velocity);
  w.put(s.attitude);
  w.put(s.omega);
}
RigidBodyState read_rigid_body_state(BinaryReader& r) {
  RigidBodyState s;
  s.position = r.get_vec3();
  s.velocity = r.get_vec3();
  s.attitude = r.get_quat();
  s.omega = r.get_vec3();
  return s;
}

void write_state(BinaryWriter& w, const MultibodyState& s) {
  write_state(w, s.main);
  w.put(static_cast<std::int64_t>(s.components.size()));
  for (const ComponentState& c : s.components) w.put(c.angle), w.put(c.rate);
}
MultibodyState read_multibody_state(BinaryReader& r) {
  MultibodyState s;
  s.main = read_rigid_body_state(r);
  const std::int64_t n = r.get_int();
  if (n < 0 || n > 100000) throw std::runtime_error("bad component count in checkpoint");
  for (std::int64_t i = 0; i < n; ++i) {
    const double a = r.get_double();
    s.components.push_back({a, r.get_double()});
  }
  return s;
}

void write_state(BinaryWriter& w, const EjectorState& s) {
  w.put(s.active);
  w.put(s.point_at_release);
  w.put(s.direction_at_release);
}
EjectorState read_ejector_state(BinaryReader& r) {
  EjectorState s;
  s.active = r.get_bool();
  s.point_at_release = r.get_vec3();
  s.direction_at_release = r.get_vec3();
  return s;
}

}  // namespace freeflight::motion
