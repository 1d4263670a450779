#include "coupling/flow_surface_output.hpp"

#include <fmt/core.h>

#include <span>
#include <vector>

#include "flow/gas.hpp"
#include "flow/wall_faces.hpp"
#include "io/vtk_writer.hpp"
#include "parallel/block_gather.hpp"
#include "parallel/collective_error.hpp"

namespace freeflight::coupling {

namespace {

// Per face: 4 corners (12), pressure, mach_relative, body, normal (3), counted in the loads.
constexpr std::size_t per_face = 19;

std::vector<double> surface_faces(const flow::FlowBlock& fb, double gamma) {
  std::vector<double> out;
  flow::for_each_wall_face(fb, [&](const flow::WallFace& f) {
    std::array<Vec3, 4> v = flow::face_vertices(fb, f);
    if (f.high) std::swap(v[1], v[3]);  // counter-clockwise seen from the fluid
    for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
    const Vec3 n = f.s_into_fluid / norm(f.s_into_fluid);
    out.insert(out.end(), {f.w[flow::p_p], flow::relative_mach(f, gamma), double(f.body), n.x, n.y, n.z,
                           flow::counts_in_loads(f) ? 1.0 : 0.0});
  });
  return out;
}

}  // namespace

std::filesystem::path write_flow_surface(const std::filesystem::path& dir, const std::string& stem, long step,
                                         const FlowBlockSet& set, double gamma, double p_ref, double q_ref,
                                         double time, const OutputRecorder& record) {
  const parallel::BlockDistribution& d = set.distribution;
  std::vector<std::size_t> local_of(d.blocks(), 0);
  for (std::size_t i = 0; i < d.local.size(); ++i) local_of[d.local[i]] = i;
  io::VtkSurface s;
  s.fields = {{"pressure", 1, {}}, {"cp", 1, {}},     {"mach_relative", 1, {}}, {"body", 1, {}},
              {"block", 1, {}},    {"normal", 3, {}}, {"in_loads", 1, {}}};
  parallel::gather_blocks_to_root(
      d, [&](std::size_t b) { return surface_faces(set.local[local_of[b]], gamma); },
      [&](std::size_t b, std::span<const double> faces) {
        for (std::size_t at = 0; at + per_face <= faces.size(); at += per_face) {
          const double* f = faces.data() + at;
          const std::int64_t first = std::int64_t(s.points.size() / 3);
          s.points.insert(s.points.end(), f, f + 12);
          for (std::int64_t c = 0; c < 4; ++c) s.quads.push_back(first + c);
          s.fields[0].values.push_back(f[12]);
          s.fields[1].values.push_back((f[12] - p_ref) / q_ref);
          s.fields[2].values.push_back(f[13]);
          s.fields[3].values.push_back(f[14]);
          s.fields[4].values.push_back(double(b));
          s.fields[5].values.insert(s.fields[5].values.end(), f + 15, f + 18);
          s.fields[6].values.push_back(f[18]);
        }
      });
  std::filesystem::path file;
  parallel::collectively([&] {
    if (d.rank != 0 || s.quads.empty()) return;
    file = dir / fmt::format("{}_surface_{:06d}.vtp", stem, step);
    record(file);
    io::write_vtp(file, s, time);
  });
  return file;
}

}  // namespace freeflight::coupling
