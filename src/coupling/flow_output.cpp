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
#include "grid/plot3d.hpp"
#include "io/csv_table.hpp"
#include "io/vtk_writer.hpp"
#include "parallel/block_gather.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {

const std::vector<std::string>& output_names() {
  static const std::vector<std::string> names = {"density",
                                                 "pressure",
                                                 "velocity_x",
                                                 "velocity_y",
                                                 "velocity_z",
                                                 "velocity_relative_x",
                                                 "velocity_relative_y",
                                                 "velocity_relative_z",
                                                 "mach_relative",
                                                 "energy_relative",
                                                 "mach"};
  return names;
}

GhostedArray<double> output_fields(const flow::FlowBlock& fb, double gamma) {
  GhostedArray<double> out(fb.cells(), fb.w.layout().ghosts, out_count, 0.0);
  for_each_index(fb.w.layout().interior().grown(1), [&](int i, int j, int k) {
    const Vec5 w = flow::get5(fb.w, i, j, k);
    const Vec3 v = flow::velocity_of(w);
    const Vec3 xt{fb.grid_velocity(i, j, k, 0), fb.grid_velocity(i, j, k, 1), fb.grid_velocity(i, j, k, 2)};
    const Vec3 vr = v - xt;
    const double a = std::sqrt(gamma * w[flow::p_p] / w[flow::p_rho]);
    out(i, j, k, out_density) = w[flow::p_rho];
    out(i, j, k, out_pressure) = w[flow::p_p];
    for (int d = 0; d < 3; ++d) {
      out(i, j, k, out_velocity + d) = v[d];
      out(i, j, k, out_velocity_relative + d) = vr[d];
    }
    out(i, j, k, out_mach_relative) = norm(vr) / a;
    out(i, j, k, out_energy_relative) = w[flow::p_p] / (gamma - 1.0) + 0.5 * w[flow::p_rho] * dot(vr, vr);
    out(i, j, k, out_mach) = norm(v) / a;
  });
  return out;
}

std::filesystem::path write_flow_vtk(const std::filesystem::path& dir, const std::string& stem, long step,
                                     const FlowBlockSet& set, double gamma, double time) {
  const std::string name = fmt::format("{}_{:06d}", stem, step);
  const std::filesystem::path vtm = dir / (name + ".vtm");
  auto piece = [&](std::size_t b) { return std::filesystem::path(name) / fmt::format("{}_{}.vts", name, b); };
  // Rank 0 makes the pieces' folder before anyone writes into it.
  parallel::collectively([&] {
    if (set.distribution.rank == 0) std::filesystem::create_directories(dir / name);
  });
  parallel::collectively([&] {
    for (std::size_t i = 0; i < set.local.size(); ++i) {
      const flow::FlowBlock& fb = set.local[i];
      const GhostedArray<double> fields = output_fields(fb, gamma);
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

namespace {

// Every write and the close checked (core/output_file.hpp): a full disk is a WriteError with its reason.
class FortranFile {
 public:
  explicit FortranFile(const std::filesystem::path& p) : m_f(p) {}
  template <class T>
  void record(const std::vector<T>& v) {
    const std::uint32_t bytes = static_cast<std::uint32_t>(v.size() * sizeof(T));
    m_f.write(&bytes, 4);
    m_f.write(v.data(), v.size() * sizeof(T));
    m_f.write(&bytes, 4);
  }
  void close() { m_f.close(); }

 private:
  OutputFile m_f;
};

}  // namespace

void write_flow_plot3d(const std::filesystem::path& dir, const std::string& stem, long step,
                       const FlowBlockSet& set, double gamma, double mach, double alpha, double time) {
  const parallel::BlockDistribution& d = set.distribution;
  std::optional<FortranFile> q;
  std::exception_ptr open_error;
  if (d.rank == 0) {
    try {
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

  // Per block: the 5 q variables, then the centres' x, y, z, each over the cells, i fastest.
  auto produce = [&](std::size_t b) {
    const flow::FlowBlock& fb = set.local[local_of[b]];
    const GhostedArray<double> f = output_fields(fb, gamma);
    const std::int64_t n = fb.grid.cell_count();
    std::vector<double> data(static_cast<std::size_t>(8 * n));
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
      ++m;
    });
    return data;
  };
  std::vector<grid::Plot3dGridBlock> centres;
  parallel::gather_blocks_to_root(d, produce, [&](std::size_t b, std::span<const double> data) {
    if (!q) return;
    const std::size_t n = data.size() / 8;
    q->record(std::vector<double>{mach, alpha, 0.0, time});
    q->record(std::vector<double>(data.begin(), data.begin() + std::ptrdiff_t(5 * n)));
    grid::Plot3dGridBlock c;
    c.dims = set.cells[b];
    c.x.assign(data.begin() + std::ptrdiff_t(5 * n), data.begin() + std::ptrdiff_t(6 * n));
    c.y.assign(data.begin() + std::ptrdiff_t(6 * n), data.begin() + std::ptrdiff_t(7 * n));
    c.z.assign(data.begin() + std::ptrdiff_t(7 * n), data.end());
    centres.push_back(std::move(c));
  });
  parallel::collectively([&] {
    if (open_error) std::rethrow_exception(open_error);
    if (!q) return;
    q->close();  // closed (and checked) before the centres are written
    q.reset();
    grid::write_plot3d(dir / fmt::format("{}_cells.xyz", stem), centres, grid::Plot3dFormat{});
  });
}

namespace {

// Trilinear map of 8 corner points c[a + 2b + 4c] at (s, t, r) in [0, 1]^3.
Vec3 trilinear(const Vec3 (&c)[8], double s, double t, double r) {
  Vec3 x{};
  for (int m = 0; m < 8; ++m) {
    const double ws = (m & 1) ? s : 1 - s, wt = (m & 2) ? t : 1 - t, wr = (m & 4) ? r : 1 - r;
    x += ws * wt * wr * c[m];
  }
  return x;
}

// Newton inversion of the trilinear map; true when the point lies inside (with a small slack).
bool invert_trilinear(const Vec3 (&c)[8], const Vec3& x, std::array<double, 3>& st) {
  st = {0.5, 0.5, 0.5};
  for (int it = 0; it < 30; ++it) {
    const Vec3 f = trilinear(c, st[0], st[1], st[2]) - x;
    Mat3 jac;
    const double h = 1e-7;
    for (int d = 0; d < 3; ++d) {
      std::array<double, 3> p = st;
      p[d] += h;
      const Vec3 df = (trilinear(c, p[0], p[1], p[2]) - x - f) / h;
      for (int r = 0; r < 3; ++r) jac(r, d) = df[r];
    }
    if (std::abs(determinant(jac)) < 1e-300) return false;
    const Vec3 dlt = inverse(jac) * f;
    for (int d = 0; d < 3; ++d) st[d] -= dlt[d];
    if (norm(dlt) < 1e-13) break;
  }
  const double slack = 1e-9;
  for (double v : st)
    if (!(v >= -slack && v <= 1 + slack)) return false;
  return true;
}

}  // namespace

int sample_point(const Vec3& x, const std::vector<flow::FlowBlock>& blocks,
                 const std::vector<GhostedArray<double>>& fields, std::array<double, out_count>& values) {
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const flow::FlowBlock& fb = blocks[b];
    const IndexBox box = fb.w.layout().interior().grown(1);
    // Nearest centre (interior and first ghost layer), then the eight dual cells that share it.
    double best = std::numeric_limits<double>::max();
    std::array<int, 3> near{0, 0, 0};
    for_each_index(box, [&](int i, int j, int k) {
      const double d2 = norm2(fb.metrics.centroid(i, j, k) - x);
      if (d2 < best) {
        best = d2;
        near = {i, j, k};
      }
    });
    for (int m = 0; m < 8; ++m) {
      const std::array<int, 3> lo{near[0] - ((m & 1) ? 1 : 0), near[1] - ((m & 2) ? 1 : 0),
                                  near[2] - ((m & 4) ? 1 : 0)};
      if (!box.contains(lo[0], lo[1], lo[2]) || !box.contains(lo[0] + 1, lo[1] + 1, lo[2] + 1)) continue;
      Vec3 c[8];
      for (int n = 0; n < 8; ++n)
        c[n] = fb.metrics.centroid(lo[0] + (n & 1), lo[1] + ((n >> 1) & 1), lo[2] + ((n >> 2) & 1));
      std::array<double, 3> st{};
      if (!invert_trilinear(c, x, st)) continue;
      for (int v = 0; v < out_count; ++v) {
        double s = 0.0;
        for (int n = 0; n < 8; ++n) {
          const double ws = (n & 1) ? st[0] : 1 - st[0], wt = (n & 2) ? st[1] : 1 - st[1],
                       wr = (n & 4) ? st[2] : 1 - st[2];
          s += ws * wt * wr * fields[b](lo[0] + (n & 1), lo[1] + ((n >> 1) & 1), lo[2] + ((n >> 2) & 1), v);
        }
        values[v] = s;
      }
      return static_cast<int>(b);
    }
  }
  return -1;
}

void write_probe(const std::filesystem::path& file, const Vec3& start, const Vec3& end, int count,
                 const FlowBlockSet& set, double gamma) {
  const parallel::BlockDistribution& d = set.distribution;
  std::vector<GhostedArray<double>> fields;
  for (const flow::FlowBlock& fb : set.local) fields.push_back(output_fields(fb, gamma));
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

}  // namespace freeflight::coupling
