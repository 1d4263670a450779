#pragma once
// VTK XML output for ParaView (DESIGN.md "Files users touch"; docs/output-files.md): one StructuredGrid
// file (.vts) per block and a multiblock file (.vtm) listing them, and PolyData surfaces of quads (.vtp).
// Binary data in the appended section, raw (no base64), 64-bit size headers (header_type="UInt64"), the
// machine's byte order.
//
// The writer takes plain views, no grid or flow types: points are the interior vertices
// (n = cells + 1, 3 components), cell data are any number of named scalar or 3-vector fields read from
// ghosted cell arrays (interior cells written, i fastest), and iblank, when given, becomes the Int32
// cell field "iblank".

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/ghosted_array.hpp"

namespace freeflight::io {

struct VtkCellField {
  std::string name;
  int components = 1;            // 1 (scalar) or 3 (vector)
  ArrayView<const double> data;  // layout n must equal the block's cells
  int first_component = 0;       // components first_component .. first_component + components - 1
};

struct VtkBlock {
  std::string name;
  std::array<int, 3> cells{0, 0, 0};
  ArrayView<const double> vertices;  // n = cells + 1, 3 components (x, y, z)
  ArrayView<const int> iblank;       // n = cells; data == nullptr: no iblank field
  std::vector<VtkCellField> fields;
};

// Writes one block as a .vts file; `time` (when given) is stored as the field "TimeValue", which
// ParaView uses as the time of the data set. Throws RunError when a view does not fit or the file
// cannot be written.
void write_vts(const std::filesystem::path& file, const VtkBlock& block, std::optional<double> time = {});

// Writes `vtm_file` listing `vts_files` (paths relative to the .vtm's folder, as written) under `names`.
void write_vtm(const std::filesystem::path& vtm_file, std::span<const std::string> names,
               std::span<const std::filesystem::path> vts_files);

// Writes a whole multiblock data set: <dir>/<stem>.vtm and <dir>/<stem>/<stem>_<n>.vts (n = 0, 1, ...
// in the order given). Returns the .vtm path.
std::filesystem::path write_vtk_multiblock(const std::filesystem::path& vtm_file,
                                           std::span<const VtkBlock> blocks, std::optional<double> time = {});

// A surface of quadrilaterals with cell data, for write_vtp. Plain arrays, no grid types.
struct VtkSurfaceField {
  std::string name;
  int components = 1;          // 1 (scalar) or 3 (vector)
  std::vector<double> values;  // components per quad, quad after quad
};
struct VtkSurface {
  std::vector<double> points;       // x, y, z per point
  std::vector<std::int64_t> quads;  // 4 point indices per quad (0-based), counter-clockwise seen from
                                    // the side its normal points to
  std::vector<VtkSurfaceField> fields;
};

// Writes `surface` as a PolyData .vtp file (appended raw data, as write_vts), `time` as "TimeValue".
// Throws RunError when a field or a quad does not fit or the file cannot be written.
void write_vtp(const std::filesystem::path& file, const VtkSurface& surface, std::optional<double> time = {});

}  // namespace freeflight::io
