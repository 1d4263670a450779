#include "io/vtk_writer.hpp"

#include <fmt/core.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "core/error.hpp"
#include "core/output_file.hpp"

namespace freeflight::io {

namespace {

const char* byte_order_name() {
  return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The appended section: each array is a UInt64 byte count followed by the raw values.
class Appended {
 public:
  std::uint64_t offset() const { return m_data.size(); }
  template <class T>
  void add(const std::vector<T>& v) {
    const std::uint64_t bytes = v.size() * sizeof(T);
    append(&bytes, sizeof bytes);
    append(v.data(), bytes);
  }
  const std::string& data() const { return m_data; }

 private:
  void append(const void* p, std::size_t n) { m_data.append(static_cast<const char*>(p), n); }
  std::string m_data;
};

template <class T>
void check_layout(const ArrayView<T>& v, std::array<int, 3> n, int min_comp, const std::string& what) {
  if (v.data == nullptr || v.layout.n != n || v.layout.ncomp < min_comp)
    throw RunError(fmt::format("VTK output: {} has size ({}, {}, {}) x {} where ({}, {}, {}) x {} is needed",
                               what, v.layout.n[0], v.layout.n[1], v.layout.n[2], v.layout.ncomp, n[0], n[1],
                               n[2], min_comp));
}

void write_file(const std::filesystem::path& file, const std::string& head, const std::string& body,
                const std::string& tail) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  write_whole_file(file, {head, body, tail});  // every write and the close checked (full disk)
}

}  // namespace

void write_vts(const std::filesystem::path& file, const VtkBlock& b, std::optional<double> time) {
  const auto c = b.cells;
  const std::array<int, 3> nv{c[0] + 1, c[1] + 1, c[2] + 1};
  const IndexBox cells{{0, 0, 0}, c}, verts{{0, 0, 0}, nv};
  check_layout(b.vertices, nv, 3, fmt::format("block '{}' vertices", b.name));
  const std::string extent = fmt::format("0 {} 0 {} 0 {}", c[0], c[1], c[2]);

  Appended app;
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += fmt::format(
      "<VTKFile type=\"StructuredGrid\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt64\">\n",
      byte_order_name());
  xml += fmt::format("  <StructuredGrid WholeExtent=\"{}\">\n", extent);
  if (time)
    xml += fmt::format(
        "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{:.17g}</DataArray>\n    </FieldData>\n",
        *time);
  xml += fmt::format("    <Piece Extent=\"{}\">\n", extent);
  xml += "      <CellData>\n";
  for (const auto& f : b.fields) {
    if (f.components != 1 && f.components != 3)
      throw RunError(
          fmt::format("VTK output: field '{}' has {} components (1 or 3 allowed)", f.name, f.components));
    check_layout(f.data, c, f.first_component + f.components,
                 fmt::format("field '{}' of block '{}'", f.name, b.name));
    std::vector<double> v;
    v.reserve(static_cast<std::size_t>(cells.count() * f.components));
    for_each_index(cells, [&](int i, int j, int k) {
      for (int m = 0; m < f.components; ++m) v.push_back(f.data(i, j, k, f.first_component + m));
    });
    xml += fmt::format(
        "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
        "offset=\"{}\"/>\n",
        xml_escape(f.name), f.components, app.offset());
    app.add(v);
  }
  if (b.iblank.data != nullptr) {
    check_layout(b.iblank, c, 1, fmt::format("iblank of block '{}'", b.name));
    std::vector<std::int32_t> v;
    v.reserve(static_cast<std::size_t>(cells.count()));
    for_each_index(cells, [&](int i, int j, int k) { v.push_back(b.iblank(i, j, k)); });
    xml += fmt::format(
        "        <DataArray type=\"Int32\" Name=\"iblank\" NumberOfComponents=\"1\" format=\"appended\" "
        "offset=\"{}\"/>\n",
        app.offset());
    app.add(v);
  }
  xml += "      </CellData>\n      <Points>\n";
  {
    std::vector<double> v;
    v.reserve(static_cast<std::size_t>(verts.count() * 3));
    for_each_index(verts, [&](int i, int j, int k) {
      for (int m = 0; m < 3; ++m) v.push_back(b.vertices(i, j, k, m));
    });
    xml += fmt::format(
        "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" "
        "offset=\"{}\"/>\n",
        app.offset());
    app.add(v);
  }
  xml += "      </Points>\n    </Piece>\n  </StructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  write_file(file, xml, app.data(), "\n  </AppendedData>\n</VTKFile>\n");
}

void write_vtp(const std::filesystem::path& file, const VtkSurface& s, std::optional<double> time) {
  if (s.points.size() % 3 != 0 || s.quads.size() % 4 != 0)
    throw RunError(fmt::format("VTK output: {}: {} point coordinates and {} quad corners (3 and 4 per item)",
                               file.string(), s.points.size(), s.quads.size()));
  const std::size_t np = s.points.size() / 3, nq = s.quads.size() / 4;
  for (std::int64_t q : s.quads)
    if (q < 0 || std::uint64_t(q) >= np)
      throw RunError(fmt::format("VTK output: {}: a quad refers to point {} of {}", file.string(), q, np));
  Appended app;
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += fmt::format("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt64\">\n",
                     byte_order_name());
  xml += "  <PolyData>\n";
  if (time)
    xml += fmt::format(
        "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{:.17g}</DataArray>\n    </FieldData>\n",
        *time);
  xml += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
      "NumberOfPolys=\"{}\">\n",
      np, nq);
  xml += "      <CellData>\n";
  for (const VtkSurfaceField& f : s.fields) {
    if (f.components != 1 && f.components != 3)
      throw RunError(
          fmt::format("VTK output: field '{}' has {} components (1 or 3 allowed)", f.name, f.components));
    if (f.values.size() != nq * std::size_t(f.components))
      throw RunError(fmt::format("VTK output: field '{}' has {} values for {} quads of {} components", f.name,
                                 f.values.size(), nq, f.components));
    xml += fmt::format(
        "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
        "offset=\"{}\"/>\n",
        xml_escape(f.name), f.components, app.offset());
    app.add(f.values);
  }
  xml += "      </CellData>\n      <Points>\n";
  xml += fmt::format(
      "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" "
      "offset=\"{}\"/>\n",
      app.offset());
  app.add(s.points);
  xml += "      </Points>\n      <Polys>\n";
  xml += fmt::format(
      "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n",
      app.offset());
  app.add(s.quads);
  std::vector<std::int64_t> offsets(nq);
  for (std::size_t q = 0; q < nq; ++q) offsets[q] = std::int64_t(4 * (q + 1));
  xml +=
      fmt::format("        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n",
                  app.offset());
  app.add(offsets);
  xml += "      </Polys>\n    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  write_file(file, xml, app.data(), "\n  </AppendedData>\n</VTKFile>\n");
}

void write_vtm(const std::filesystem::path& vtm_file, std::span<const std::string> names,
               std::span<const std::filesystem::path> vts_files) {
  if (names.size() != vts_files.size()) throw RunError("VTK output: one name per .vts file is needed");
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += fmt::format(
      "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt64\">\n",
      byte_order_name());
  xml += "  <vtkMultiBlockDataSet>\n";
  for (std::size_t n = 0; n < names.size(); ++n)
    xml += fmt::format("    <DataSet index=\"{}\" name=\"{}\" file=\"{}\"/>\n", n, xml_escape(names[n]),
                       xml_escape(vts_files[n].generic_string()));
  xml += "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
  write_file(vtm_file, xml, {}, {});
}

std::filesystem::path write_vtk_multiblock(const std::filesystem::path& vtm_file,
                                           std::span<const VtkBlock> blocks, std::optional<double> time) {
  const std::string stem = vtm_file.stem().string();
  const std::filesystem::path dir = vtm_file.parent_path();
  std::vector<std::string> names;
  std::vector<std::filesystem::path> rel;
  for (std::size_t n = 0; n < blocks.size(); ++n) {
    const std::filesystem::path r = std::filesystem::path(stem) / fmt::format("{}_{}.vts", stem, n);
    write_vts(dir / r, blocks[n], time);
    names.push_back(blocks[n].name);
    rel.push_back(r);
  }
  write_vtm(vtm_file, names, rel);
  return vtm_file;
}

}  // namespace freeflight::io
