#include "coupling/overset_output.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "io/csv_table.hpp"
#include "io/vtk_writer.hpp"

namespace freeflight::coupling {

namespace {

// The cell fields besides iblank, components of one array.
enum AssemblyField { af_donor_grid, af_orphan, af_non_field, af_fresh, af_count };

// Interior vertices (no ghosts) at the grid's pose in C.
GhostedArray<double> vertices_at(const grid::StructuredBlock& b, const RigidTransform& pose) {
  GhostedArray<double> v(b.vertex_counts(), 0, 3);
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    const Vec3 x = pose.apply(b.vertex(i, j, k));
    v(i, j, k, 0) = x.x;
    v(i, j, k, 1) = x.y;
    v(i, j, k, 2) = x.z;
  });
  return v;
}

std::vector<GhostedArray<double>> assembly_fields(std::span<const overset::OversetGrid> grids,
                                                  const overset::Assembly& a) {
  std::vector<GhostedArray<double>> f;
  for (const overset::OversetGrid& g : grids) {
    f.emplace_back(g.cells(), 0, af_count, 0.0);
    for_each_index(g.block0.cell_box(),
                   [&](int i, int j, int k) { f.back()(i, j, k, af_donor_grid) = -1.0; });
  }
  auto inside = [&](int grid, const std::array<int, 3>& c) {
    if (grid < 0 || std::size_t(grid) >= grids.size()) return false;
    const std::array<int, 3> n = grids[std::size_t(grid)].cells();
    for (int d = 0; d < 3; ++d)
      if (c[std::size_t(d)] < 0 || c[std::size_t(d)] >= n[std::size_t(d)]) return false;
    return true;
  };
  for (const overset::Receiver& r : a.receivers) {
    if (!inside(r.grid, r.cell)) continue;
    GhostedArray<double>& x = f[std::size_t(r.grid)];
    const auto [i, j, k] = r.cell;
    x(i, j, k, af_donor_grid) = r.orphan ? -1.0 : double(r.donor.grid);
    x(i, j, k, af_orphan) = r.orphan ? 1.0 : 0.0;
    x(i, j, k, af_non_field) = double(r.non_field_members);
  }
  for (const overset::FreshCell& c : a.fresh)
    if (inside(c.grid, c.cell)) f[std::size_t(c.grid)](c.cell[0], c.cell[1], c.cell[2], af_fresh) = 1.0;
  return f;
}

}  // namespace

std::vector<std::filesystem::path> write_assembly_vtk(
    const std::filesystem::path& folder, const std::string& stem, std::span<const overset::OversetGrid> grids,
    std::span<const RigidTransform> poses, const overset::Assembly& assembly, const OutputRecorder& record) {
  if (poses.size() != grids.size() || assembly.iblank.size() != grids.size())
    throw std::invalid_argument("write_assembly_vtk: one pose and one iblank array per grid expected");
  const std::filesystem::path vtm = folder / (stem + ".vtm");
  const std::filesystem::path csv = folder / (stem + "_orphans.csv");
  std::vector<std::filesystem::path> pieces, files{vtm};
  for (std::size_t g = 0; g < grids.size(); ++g) {
    pieces.push_back(std::filesystem::path(stem) / fmt::format("{}_{}.vts", stem, g));
    files.push_back(folder / pieces.back());
  }
  files.push_back(csv);
  for (const std::filesystem::path& f : files) record(f);
  std::filesystem::create_directories(folder / stem);

  const std::vector<GhostedArray<double>> fields = assembly_fields(grids, assembly);
  std::vector<std::string> names;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const overset::OversetGrid& og = grids[g];
    const GhostedArray<double> v = vertices_at(og.block0, poses[g]);
    const ArrayView<const double> f = fields[g].view();
    io::VtkBlock vb;
    vb.name = og.name;
    vb.cells = og.cells();
    vb.vertices = v.view();
    vb.iblank = assembly.iblank[g].view();
    vb.fields = {{"donor_grid", 1, f, af_donor_grid},
                 {"orphan", 1, f, af_orphan},
                 {"non_field_members", 1, f, af_non_field},
                 {"fresh", 1, f, af_fresh}};
    io::write_vts(files[g + 1], vb);
    names.push_back(og.name);
  }
  io::write_vtm(vtm, names, pieces);

  io::CsvTable t(csv, {"grid", "i", "j", "k", "x", "y", "z"});
  for (const overset::Receiver& r : assembly.receivers)
    if (r.orphan)
      t.row({double(r.grid), double(r.cell[0] + 1), double(r.cell[1] + 1), double(r.cell[2] + 1),
             r.position.x, r.position.y, r.position.z});
  t.close();
  return files;
}

}  // namespace freeflight::coupling
