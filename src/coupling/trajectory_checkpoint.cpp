#include "coupling/trajectory_checkpoint.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/error.hpp"
#include "motion/state_io.hpp"

namespace freeflight::coupling {

namespace {
constexpr std::string_view magic = "freeflight trajectory checkpoint v1";
}

void write_trajectory_checkpoint(const std::filesystem::path& file, const TrajectoryCheckpoint& c) {
  motion::BinaryWriter w;
  w.put(magic);
  w.put(static_cast<std::int64_t>(c.step));
  w.put(c.dt);
  w.put(static_cast<std::int64_t>(c.bodies.size()));
  for (const TrajectoryBodyCheckpoint& b : c.bodies) {
    w.put(b.name);
    w.put(b.released);
    motion::write_state(w, b.state);
    w.put(static_cast<std::int64_t>(b.ejectors.size()));
    for (const motion::EjectorState& e : b.ejectors) motion::write_state(w, e);
    w.put(b.last_roll);
  }
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
    if (!out) throw RunError(fmt::format("{}: cannot write the checkpoint", tmp.string()));
  }
  std::filesystem::rename(tmp, file);
}

TrajectoryCheckpoint read_trajectory_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read the checkpoint", file.string()));
  std::string bytes;
  try {  // (a directory opens, then throws std::ios_base::failure on the first read)
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::ios_base::failure& e) {
    throw InputError(fmt::format("{}: cannot read the checkpoint: {}", file.string(), e.what()));
  }
  try {
    motion::BinaryReader r(bytes);
    if (r.get_string() != magic) throw std::runtime_error("not a trajectory checkpoint");
    TrajectoryCheckpoint c;
    c.step = static_cast<long>(r.get_int());
    c.dt = r.get_double();
    const std::int64_t n = r.get_int();
    if (n < 0 || n > 10000) throw std::runtime_error("bad body count");
    for (std::int64_t i = 0; i < n; ++i) {
      TrajectoryBodyCheckpoint b;
      b.name = r.get_string();
      b.released = r.get_bool();
      b.state = motion::read_multibody_state(r);
      const std::int64_t ne = r.get_int();
      if (ne < 0 || ne > 10000) throw std::runtime_error("bad ejector count");
      for (std::int64_t e = 0; e < ne; ++e) b.ejectors.push_back(motion::read_ejector_state(r));
      b.last_roll = r.get_double();
      c.bodies.push_back(std::move(b));
    }
    if (!r.at_end()) throw std::runtime_error("trailing data");
    return c;
  } catch (const std::runtime_error& e) {
    throw InputError(
        fmt::format("{}: {}, expected a freeflight trajectory checkpoint", file.string(), e.what()));
  }
}

}  // namespace freeflight::coupling
