#pragma once
// Plot3D solution output (docs/plot3d.md):
//  - q files: per block a header (Mach, alpha, Reynolds number, time) and 5 variables at the VERTICES,
//    as Plot3D readers (ParaView, Tecplot, FieldView) expect, so the q file pairs with the Plot3D grid
//    file of the same blocks. freeflight is cell-centred: each vertex value is the plain average of the 8
//    cells around it (ghost cells included, so boundary vertices see the boundary condition), skipping
//    hole cells (iblank 0) when some neighbour is not a hole.
//  - function files: any number of cell-centred variables at the CELLS (dims = cells), unaveraged, for
//    exact post-processing; pair it with a grid file of cell centroids.
// Binary or ASCII, with or without Fortran record markers, either byte order, single or double precision,
// multi- or single-grid: the same layout rules as grid/plot3d.hpp.
//
// The writer takes plain views (io depends on core only): what the variables are is the caller's choice
// (the flow output writes the "visualisation-corrected" relative variables of thesis eq. 53-54).

#include <array>
#include <filesystem>
#include <span>

#include "core/binary_io.hpp"
#include "core/ghosted_array.hpp"

namespace freeflight::io {

struct Plot3dSolutionFormat {
  bool ascii = false;
  bool record_markers = true;
  ByteOrder byte_order = ByteOrder::little;
  bool single_precision = false;
  bool multi_grid = true;
};

// Readers derive Cp = (p - 1/gamma) / (mach^2 / 2) from `mach` (VTK's vtkMultiBlockPLOT3DReader, with
// rho_inf = a_inf = 1): it must be the free-stream Mach in the frame of the q file's velocities (for
// freeflight's relative variables, relative to the grid; docs/plot3d.md "The q header").
struct Plot3dQHeader {
  double mach = 0.0;
  double alpha = 0.0;  // degrees, by Plot3D convention
  double reynolds = 0.0;
  double time = 0.0;
};

struct Plot3dQBlock {
  std::array<int, 3> cells{0, 0, 0};
  ArrayView<const double> q;    // cells, >= 1 ghost layer, >= 5 components (the first 5 are written)
  ArrayView<const int> iblank;  // cells with the same ghosts, or data == nullptr (no cell is a hole)
  Plot3dQHeader header;
};

struct Plot3dFunctionBlock {
  std::array<int, 3> cells{0, 0, 0};
  ArrayView<const double> values;  // cells, any ghosts; every component is written
};

// The vertex values of one block, q[c][m], m = vertex index with i fastest (what the q file holds).
std::array<std::vector<double>, 5> vertex_average(const Plot3dQBlock& block);

void write_plot3d_q(const std::filesystem::path& file, std::span<const Plot3dQBlock> blocks,
                    const Plot3dSolutionFormat& format);
void write_plot3d_function(const std::filesystem::path& file, std::span<const Plot3dFunctionBlock> blocks,
                           const Plot3dSolutionFormat& format);

}  // namespace freeflight::io
