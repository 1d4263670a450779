#pragma once
// Exact binary serialisation of motion states for checkpoints: every double is written as its 8 bytes, so
// a restart continues bit for bit (DESIGN.md "Files users touch"). Little-endian hosts only (checked).

#include <cstdint>
#include <string>
#include <string_view>

#include "motion/ejector.hpp"
#include "motion/multibody.hpp"

namespace freeflight::motion {

class BinaryWriter {
 public:
  void put(double v);
  void put(std::int64_t v);
  void put(bool v) { put(static_cast<std::int64_t>(v ? 1 : 0)); }
  void put(const Vec3& v) { put(v.x), put(v.y), put(v.z); }
  void put(const Quat& q) { put(q.w), put(q.x), put(q.y), put(q.z); }
  void put(std::string_view s);
  void put(const char* s) { put(std::string_view(s)); }  // not the bool overload
  const std::string& bytes() const { return m_bytes; }

 private:
  std::string m_bytes;
};

// Reads what BinaryWriter wrote; throws std::runtime_error on a truncated buffer.
class BinaryReader {
 public:
  explicit BinaryReader(std::string_view bytes) : m_bytes(bytes) {}
  double get_double();
  std::int64_t get_int();
  bool get_bool() { return get_int() != 0; }
  Vec3 get_vec3();
  Quat get_quat();
  std::string get_string();
  bool at_end() const { return m_pos == m_bytes.size(); }

 private:
  void take(void* out, std::size_t n);
  std::string_view m_bytes;
  std::size_t m_pos = 0;
};

void write_state(BinaryWriter& w, const RigidBodyState& s);
RigidBodyState read_rigid_body_state(BinaryReader& r);
void write_state(BinaryWriter& w, const MultibodyState& s);
MultibodyState read_multibody_state(BinaryReader& r);
void write_state(BinaryWriter& w, const EjectorState& s);
EjectorState read_ejector_state(BinaryReader& r);

}  // namespace freeflight::motion
