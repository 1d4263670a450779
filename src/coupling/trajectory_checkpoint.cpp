#include "coupling/trajectory_checkpoint.hpp"

#include "core/output_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "motion/state_io.hpp"

namespace freeflight::coupling {

std::vector<std::filesystem::path> trajectory_checkpoint_files(const std::filesystem::path& file) {
  return {file, temporary_of(file), previous_of(file)};
}

void write_trajectory_checkpoint(const std::filesystem::path& file, const TrajectoryCheckpoint& c) {
  motion::BinaryWriter s;
  s.put(c.dt);
  s.put(static_cast<std::int64_t>(c.bodies.size()));
  for (const TrajectoryBodyCheckpoint& b : c.bodies) {
    s.put(b.name);
    s.put(b.released);
    motion::write_state(s, b.state);
    s.put(static_cast<std::int64_t>(b.ejectors.size()));
    for (const motion::EjectorState& e : b.ejectors) motion::write_state(s, e);
    s.put(b.last_roll);
  }
  CheckpointMeta meta = c.meta;
  meta.step = c.step;
  meta.time = static_cast<double>(c.step) * c.dt;
  ByteWriter w;
  write_meta(w, meta);
  w.text(s.bytes());
  write_checkpoint_file(file, CheckpointKind::trajectory, trajectory_checkpoint_version, w.buffer());
}

TrajectoryCheckpoint read_trajectory_checkpoint(const std::filesystem::path& file) {
  const OpenedCheckpoint opened =
      open_checkpoint(file, CheckpointKind::trajectory, trajectory_checkpoint_version);
  ByteReader r(opened.payload, opened.file);
  TrajectoryCheckpoint c;
  c.meta = read_meta(r);
  c.step = static_cast<long>(c.meta.step);
  const std::string state = r.text();
  if (!r.at_end()) r.corrupt("it has bytes after its state");
  try {
    motion::BinaryReader s(state);
    c.dt = s.get_double();
    if (!(std::isfinite(c.dt) && c.dt > 0.0))
      throw std::runtime_error(fmt::format("its time step {} is out of range", c.dt));
    const std::int64_t n = s.get_int();
    if (n < 0 || n > 10000) throw std::runtime_error("its body count is out of range");
    for (std::int64_t i = 0; i < n; ++i) {
      TrajectoryBodyCheckpoint b;
      b.name = s.get_string();
      b.released = s.get_bool();
      b.state = motion::read_multibody_state(s);
      const std::int64_t ne = s.get_int();
      if (ne < 0 || ne > 10000) throw std::runtime_error("an ejector count is out of range");
      for (std::int64_t e = 0; e < ne; ++e) b.ejectors.push_back(motion::read_ejector_state(s));
      b.last_roll = s.get_double();
      c.bodies.push_back(std::move(b));
    }
    if (!s.at_end()) throw std::runtime_error("trailing data");
  } catch (const std::runtime_error& e) {
    r.corrupt(e.what());
  }
  return c;
}

}  // namespace freeflight::coupling
