#include "coupling/flow_cgns_output.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <exception>
#include <optional>
#include <set>
#include <span>

#include "coupling/flow_output.hpp"
#include "io/cgns_solution.hpp"
#include "parallel/block_gather.hpp"
#include "parallel/collective_error.hpp"

namespace freeflight::coupling {

// The output variables (flow/output_fields.hpp).
using flow::out_count;
using flow::out_density;
using flow::out_mach;
using flow::out_mach_relative;
using flow::out_pressure;
using flow::out_velocity;

const std::vector<std::string>& cgns_output_names() {
  // SIDS data names where SIDS has the quantity (Density, Pressure, VelocityX/Y/Z, Mach); the relative
  // ones in the same style, so ParaView's reader joins ...X/Y/Z into vectors as it does for Velocity.
  static const std::vector<std::string> names = {"Density",
                                                 "Pressure",
                                                 "VelocityX",
                                                 "VelocityY",
                                                 "VelocityZ",
                                                 "VelocityRelativeX",
                                                 "VelocityRelativeY",
                                                 "VelocityRelativeZ",
                                                 "MachRelative",
                                                 "EnergyStagnationDensityRelative",
                                                 "Mach"};
  return names;
}

namespace {

// What each output variable is made of (mass, length, time, temperature, angle), in OutputVar order: for
// the SIDS names (cgnscheck knows their exponents) and the Mach numbers; the other user-defined names
// inherit the base's class.
std::optional<io::CgnsExponents> exponents_of(int var) {
  constexpr io::CgnsExponents density{1, -3, 0, 0, 0}, pressure{1, -1, -2, 0, 0}, velocity{0, 1, -1, 0, 0},
      number{0, 0, 0, 0, 0};
  if (var == out_density) return density;
  if (var == out_pressure) return pressure;
  if (var >= out_velocity && var < out_velocity + 3) return velocity;
  if (var == out_mach || var == out_mach_relative) return number;
  return std::nullopt;
}

std::vector<std::string> zone_names(const std::vector<std::string>& blocks) {
  std::vector<std::string> out;
  std::set<std::string> taken;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::string& n = blocks[b];
    const bool usable =
        !n.empty() && n.size() <= 32 && n.find('/') == std::string::npos && !taken.contains(n);
    std::string name = usable ? n : fmt::format("block{}", b + 1);
    while (taken.contains(name)) name += "_";  // "block2" given to an earlier block by the deck
    taken.insert(name);
    out.push_back(name);
  }
  return out;
}

}  // namespace

std::filesystem::path write_flow_cgns(const std::filesystem::path& dir, const std::string& stem, long step,
                                      const FlowBlockSet& set, double gamma,
                                      std::span<const Vec3> frame_velocity, double time,
                                      const OutputRecorder& record) {
  const parallel::BlockDistribution& d = set.distribution;
  const std::filesystem::path file = dir / fmt::format("{}_{:06d}.cgns", stem, step);
  std::optional<io::CgnsSolutionWriter> writer;
  std::exception_ptr open_error;
  if (d.rank == 0) {
    try {
      record(file);
      writer.emplace(file, time, step);
    } catch (...) {
      open_error = std::current_exception();
    }
  }
  std::vector<std::size_t> local_of(d.blocks(), 0);
  for (std::size_t i = 0; i < d.local.size(); ++i) local_of[d.local[i]] = i;
  const std::vector<std::string> names = zone_names(set.names);

  // Per block: x, y, z over the interior vertices, then the out_count fields and the iblank over the
  // interior cells, each i fastest.
  auto produce = [&](std::size_t b) {
    const flow::FlowBlock& fb = set.local[local_of[b]];
    const GhostedArray<double> f = flow::output_fields(fb, gamma, frame_velocity[local_of[b]]);
    const std::size_t nv = std::size_t(fb.grid.vertex_box().count());
    const std::size_t nc = std::size_t(fb.grid.cell_count());
    std::vector<double> data(3 * nv + (out_count + 1) * nc);
    std::size_t m = 0;
    for_each_index(fb.grid.vertex_box(), [&](int i, int j, int k) {
      const Vec3 x = fb.grid.vertex(i, j, k);
      data[m] = x.x;
      data[nv + m] = x.y;
      data[2 * nv + m] = x.z;
      ++m;
    });
    m = 0;
    const auto ib = fb.grid.iblank().view();
    for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
      for (int c = 0; c < out_count; ++c) data[3 * nv + std::size_t(c) * nc + m] = f(i, j, k, c);
      data[3 * nv + out_count * nc + m] = double(ib(i, j, k));
      ++m;
    });
    return data;
  };
  parallel::gather_blocks_to_root(d, produce, [&](std::size_t b, std::span<const double> data) {
    if (!writer) return;
    const std::array<int, 3> n = set.cells[b];
    const std::size_t nv = std::size_t(n[0] + 1) * (n[1] + 1) * (n[2] + 1);
    const std::size_t nc = std::size_t(n[0]) * n[1] * n[2];
    std::vector<int> iblank(nc);
    const std::span<const double> ib = data.subspan(3 * nv + out_count * nc, nc);
    std::transform(ib.begin(), ib.end(), iblank.begin(), [](double v) { return int(v); });
    io::CgnsZoneSolution z;
    z.name = names[b];
    z.vertices = {n[0] + 1, n[1] + 1, n[2] + 1};
    z.x = data.subspan(0, nv);
    z.y = data.subspan(nv, nv);
    z.z = data.subspan(2 * nv, nv);
    z.iblank = iblank;
    for (int c = 0; c < out_count; ++c)
      z.fields.push_back({cgns_output_names()[std::size_t(c)], data.subspan(3 * nv + std::size_t(c) * nc, nc),
                          exponents_of(c)});
    writer->add_zone(z);
  });
  parallel::collectively([&] {
    if (open_error) std::rethrow_exception(open_error);
    if (writer) writer->close();
  });
  return file;
}

}  // namespace freeflight::coupling
