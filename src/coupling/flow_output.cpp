#include "coupling/flow_output.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <span>

#include "core/error.hpp"
#include "core/output_file.hpp"
#include "flow/gas.hpp"
#include "flow/wall_faces.hpp"
#include "grid/cell_locator.hpp"
#include "grid/plot3d.hpp"
#include "io/csv_table.hpp"
#include "io/fortran_records.hpp"
#include "io/vtk_writer.hpp"
#include "parallel/block_gather.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {

// The output variables (flow/output_fields.hpp).
using flow::out_count;
using flow::out_density;
using flow::out_energy_relative;
using flow::out_mach;
using flow::out_mach_relative;
using flow::out_pressure;
using flow::out_velocity;
using flow::out_velocity_relative;
using flow::output_fields;
using flow::output_names;

std::vector<Vec3> legacy_frame_velocities(const FlowBlockSet& set) {
  std::vector<Vec3> v;
  for (const flow::FlowBlock& fb : set.local) v.push_back(fb.motion.velocity);
  return v;
}

std::filesystem::path write_flow_vtk(const std::filesystem::path& dir, const std::string& stem, long step,
                                     const FlowBlockSet& set, double gamma,
                                     std::span<const Vec3> frame_velocity, double time,
                                     const OutputRecorder& record) {
  const std::string name = fmt::format("{}_{:06d}", stem, step);
  const std::filesystem::path vtm = dir / (name + ".vtm");
  auto piece = [&](std::size_t b) { return std::filesystem::path(name) / fmt::format("{}_{}.vts", name, b); };
  // Rank 0 makes the pieces' folder before anyone writes into it.
  parallel::collectively([&] {
    if (set.distribution.rank != 0) return;
    record(vtm);
    for (std::size_t b = 0; b < set.names.size(); ++b) record(dir / piece(b));
    std::filesystem::create_directories(dir / name);
  });
  parallel::collectively([&] {
    for (std::size_t i = 0; i < set.local.size(); ++i) {
      const flow::FlowBlock& fb = set.local[i];
      const GhostedArray<double> fields = output_fields(fb, gamma, frame_velocity[i]);
      const ArrayView<const double> f = fields.view();
      io::VtkBlock vb;
      vb.name = fb.grid.name();
      vb.cells = fb.cells();
      vb.vertices = fb.grid.vertices().view();
      vb.iblank = fb.grid.iblank().view();
      vb.fields = {{"density", 1, f, out_density},
                   {"pressure", 1, f, out_pressure},
                   {"velocity", 3, f, out_velocity},
                   {"velocity_relative", 3, f, out_velocity_relative},
                   {"mach_relative", 1, f, out_mach_relative},
                   {"energy_relative", 1, f, out_energy_relative},
                   {"mach", 1, f, out_mach}};
      io::write_vts(dir / piece(set.distribution.local[i]), vb, time);
    }
    if (set.distribution.rank == 0) {
      std::vector<std::filesystem::path> pieces;
      for (std::size_t b = 0; b < set.names.size(); ++b) pieces.push_back(piece(b));
      io::write_vtm(vtm, set.names, pieces);
    }
  });
  return vtm;
}

RelativeFreestream relative_freestream(const Vec3& freestream_velocity, const Vec3& frame_velocity) {
  RelativeFreestream r;
  r.velocity = freestream_velocity - frame_velocity;
  r.mach = norm(r.velocity);
  r.alpha_deg = std::atan2(r.velocity.y, r.velocity.x) * 180.0 / M_PI;
  return r;
}

std::filesystem::path write_flow_plot3d(const std::filesystem::path& dir, const std::string& stem, long step,
                                        const FlowBlockSet& set, double gamma,
                                        const Vec3& freestream_velocity, std::span<const Vec3> frame_velocity,
                                        double time, const OutputRecorder& record, bool with_iblank) {
  const parallel::BlockDistribution& d = set.distribution;
  std::optional<io::FortranRecordFile> q;
  std::exception_ptr open_error;
  if (d.rank == 0) {
    try {
      record(dir / fmt::format("{}_{:06d}.q", stem, step));
      q.emplace(dir / fmt::format("{}_{:06d}.q", stem, step));
      q->record(std::vector<std::int32_t>{static_cast<std::int32_t>(d.blocks())});
      std::vector<std::int32_t> dims;
      for (const std::array<int, 3>& n : set.cells)
        for (int dd = 0; dd < 3; ++dd) dims.push_back(n[dd]);
      q->record(dims);
    } catch (...) {
      open_error = std::current_exception();
      q.reset();
    }
  }
  std::vector<std::size_t> local_of(d.blocks(), 0);
  for (std::size_t i = 0; i < d.local.size(); ++i) local_of[d.local[i]] = i;

  // Per block: the 5 q variables, then the centres' x, y, z (and the iblank), each over the cells, i
  // fastest; then the header's relative Mach and alpha and whether the grid rotates (what only the owner
  // knows).
  constexpr std::size_t trailer = 3;
  const std::size_t arrays = with_iblank ? 9 : 8;
  auto produce = [&](std::size_t b) {
    const flow::FlowBlock& fb = set.local[local_of[b]];
    const GhostedArray<double> f = output_fields(fb, gamma, frame_velocity[local_of[b]]);
    const std::int64_t n = fb.grid.cell_count();
    std::vector<double> data(arrays * static_cast<std::size_t>(n) + trailer);
    std::size_t m = 0;
    for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
      const double rho = f(i, j, k, out_density);
      const Vec3 x = fb.metrics.centroid(i, j, k);
      const double v[8] = {rho,
                           rho * f(i, j, k, out_velocity_relative + 0),  // thesis eq. 53
                           rho * f(i, j, k, out_velocity_relative + 1),
                           rho * f(i, j, k, out_velocity_relative + 2),
                           f(i, j, k, out_energy_relative),
                           x.x,
                           x.y,
                           x.z};
      for (int c = 0; c < 8; ++c) data[static_cast<std::size_t>(c * n) + m] = v[c];
      if (with_iblank) data[static_cast<std::size_t>(8 * n) + m] = double(fb.grid.iblank()(i, j, k));
      ++m;
    });
    const RelativeFreestream rel = relative_freestream(freestream_velocity, frame_velocity[local_of[b]]);
    data[data.size() - 3] = rel.mach;
    data[data.size() - 2] = rel.alpha_deg;
    const flow::GridPose& pose = fb.pose;  // the grid moves once it has turned or is turning
    data[data.size() - 1] =
        norm(pose.omega) > 0.0 || !(pose.pose.R == Mat3::identity()) || norm(pose.pose.t) > 0.0 ? 1.0 : 0.0;
    return data;
  };
  std::vector<grid::Plot3dGridBlock> centres;
  bool moving = false;
  parallel::gather_blocks_to_root(d, produce, [&](std::size_t b, std::span<const double> all) {
    if (!q) return;
    const std::span<const double> data = all.first(all.size() - trailer);
    const std::size_t n = data.size() / arrays;
    q->record(std::vector<double>{all[all.size() - 3], all[all.size() - 2], 0.0, time});
    q->record(std::vector<double>(data.begin(), data.begin() + std::ptrdiff_t(5 * n)));
    moving = moving || all.back() != 0.0;
    grid::Plot3dGridBlock c;
    c.dims = set.cells[b];
    c.x.assign(data.begin() + std::ptrdiff_t(5 * n), data.begin() + std::ptrdiff_t(6 * n));
    c.y.assign(data.begin() + std::ptrdiff_t(6 * n), data.begin() + std::ptrdiff_t(7 * n));
    c.z.assign(data.begin() + std::ptrdiff_t(7 * n), data.begin() + std::ptrdiff_t(8 * n));
    // The grid file holds the cell centres, so the cell iblank is the vertex iblank as it stands.
    if (with_iblank)
      for (std::size_t m = 8 * n; m < 9 * n; ++m) c.iblank.push_back(int(data[m]));
    centres.push_back(std::move(c));
  });
  std::filesystem::path grid_file;
  parallel::collectively([&] {
    if (open_error) std::rethrow_exception(open_error);
    if (!q) return;
    q->close();  // closed (and checked) before the centres are written
    q.reset();
    // A rotating grid gets its own centres per snapshot: one shared file would pair earlier q files with
    // the latest geometry.
    grid_file =
        dir / (moving ? fmt::format("{}_{:06d}_cells.xyz", stem, step) : fmt::format("{}_cells.xyz", stem));
    record(grid_file);
    grid::Plot3dFormat format;
    format.iblank = with_iblank;
    grid::write_plot3d(grid_file, centres, format);
  });
  return grid_file;
}

int sample_point(const Vec3& x, const std::vector<flow::FlowBlock>& blocks,
                 const std::vector<GhostedArray<double>>& fields, std::array<double, out_count>& values) {
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const flow::FlowBlock& fb = blocks[b];
    // Containment by the interior cells' own hexahedra: a point between a wall and its ghost centroids
    // (below the wall) lies in no cell, though the dual cells of centroids reach there.
    const grid::CellLocator locator(fb.grid, fb.metrics);
    const std::optional<grid::CellLocation> loc = locator.locate(x);
    if (!loc) continue;
    const auto& c = loc->cell;
    if (fb.grid.iblank()(c[0], c[1], c[2]) == grid::iblank_hole) continue;
    const ArrayView<const double> f = fields[b].view();
    for (int v = 0; v < out_count; ++v) values[std::size_t(v)] = grid::interpolate(f, loc->stencil, v);
    return static_cast<int>(b);
  }
  return -1;
}

void write_probe(const std::filesystem::path& file, const Vec3& start, const Vec3& end, int count,
                 const FlowBlockSet& set, double gamma, std::span<const Vec3> frame_velocity) {
  const parallel::BlockDistribution& d = set.distribution;
  std::vector<GhostedArray<double>> fields;
  for (std::size_t i = 0; i < set.local.size(); ++i)
    fields.push_back(output_fields(set.local[i], gamma, frame_velocity[i]));
  const std::size_t np = static_cast<std::size_t>(std::max(count, 0));
  auto point = [&](std::size_t p) {
    const double s = count > 1 ? double(p) / (count - 1) : 0.0;
    return start + s * (end - start);
  };
  // Each rank samples in its own blocks; the lowest block number containing a point wins, as in one
  // rank's search in block order, and only its owner contributes the values (an exact merge).
  const double none = double(d.blocks());
  std::vector<double> found(np, none);
  std::vector<std::array<double, out_count>> local(np);
  for (std::size_t p = 0; p < np; ++p) {
    const int i = sample_point(point(p), set.local, fields, local[p]);
    if (i >= 0) found[p] = double(d.local[static_cast<std::size_t>(i)]);
  }
  std::vector<double> winner = found;
  parallel::min(winner);
  std::vector<double> values(np * out_count, 0.0);
  for (std::size_t p = 0; p < np; ++p)
    if (winner[p] < none && found[p] == winner[p])
      for (int c = 0; c < out_count; ++c) values[p * out_count + std::size_t(c)] = local[p][std::size_t(c)];
  parallel::merge_disjoint(values);

  parallel::collectively([&] {
    if (d.rank != 0) return;
    std::vector<std::string> cols = {"x", "y", "z", "found"};
    for (const std::string& n : output_names()) cols.push_back(n);
    io::CsvTable csv(file, cols);
    std::vector<double> row(cols.size());
    for (std::size_t p = 0; p < np; ++p) {
      const Vec3 x = point(p);
      const bool hit = winner[p] < none;
      row[0] = x.x;
      row[1] = x.y;
      row[2] = x.z;
      row[3] = hit ? 1.0 : 0.0;
      for (int c = 0; c < out_count; ++c)
        row[4 + std::size_t(c)] =
            hit ? values[p * out_count + std::size_t(c)] : std::numeric_limits<double>::quiet_NaN();
      csv.row(row);
    }
    csv.close();
  });
}

const std::vector<std::string>& wall_surface_columns() {
  static const std::vector<std::string> names = {"block", "i",       "j",        "k",  "x",
                                                 "y",     "z",       "nx",       "ny", "nz",
                                                 "area",  "density", "pressure", "cp", "mach_relative"};
  return names;
}

namespace {

// The rows of one block's tangent-wall faces, concatenated (wall_surface_columns() values each).
std::vector<double> wall_rows(const flow::FlowBlock& fb, std::size_t block, double gamma,
                              const Vec3& freestream_velocity, const Vec3& frame_velocity) {
  std::vector<double> rows;
  const RelativeFreestream rel = relative_freestream(freestream_velocity, frame_velocity);
  const double q_ref = 0.5 * rel.mach * rel.mach;
  flow::for_each_wall_face(fb, [&](const flow::WallFace& f) {
    const double area = norm(f.s_into_fluid);
    const Vec3 nrm = f.s_into_fluid / area;
    const double p = f.w[flow::p_p];
    const double row[] = {double(block + 1),
                          double(f.cell[0] + 1),
                          double(f.cell[1] + 1),
                          double(f.cell[2] + 1),
                          f.centroid.x,
                          f.centroid.y,
                          f.centroid.z,
                          nrm.x,
                          nrm.y,
                          nrm.z,
                          area,
                          f.w[flow::p_rho],
                          p,
                          (p - 1.0 / gamma) / q_ref,
                          flow::relative_mach(f, gamma)};
    rows.insert(rows.end(), std::begin(row), std::end(row));
  });
  return rows;
}

}  // namespace

bool write_wall_surface(const std::filesystem::path& file, const FlowBlockSet& set, double gamma,
                        const Vec3& freestream_velocity, std::span<const Vec3> frame_velocity) {
  const parallel::BlockDistribution& d = set.distribution;
  std::vector<std::size_t> local_of(d.blocks(), 0);
  for (std::size_t i = 0; i < d.local.size(); ++i) local_of[d.local[i]] = i;
  std::vector<double> all;
  parallel::gather_blocks_to_root(
      d,
      [&](std::size_t b) {
        return wall_rows(set.local[local_of[b]], b, gamma, freestream_velocity, frame_velocity[local_of[b]]);
      },
      [&](std::size_t, std::span<const double> rows) { all.insert(all.end(), rows.begin(), rows.end()); });
  bool written = false;
  parallel::collectively([&] {
    if (d.rank != 0 || all.empty()) return;
    const std::size_t nc = wall_surface_columns().size();
    io::CsvTable csv(file, wall_surface_columns());
    for (std::size_t r = 0; r + nc <= all.size(); r += nc)
      csv.row(std::span<const double>(all.data() + r, nc));
    written = true;
  });
  return written;
}

}  // namespace freeflight::coupling
