#pragma once
// Plot3D grid files (see docs/plot3d.md): 3-D "whole" grids (x, y, z of a block one after another),
// multi-grid (leading block count) or single-grid, formatted (ASCII) or unformatted (binary), binary
// with or without 4-byte Fortran record markers, either byte order, single or double precision, with or
// without an iblank array. The reader detects every one of these variants by itself.
//
// Two levels:
//  - file level: Plot3dGridBlock holds the raw vertex arrays (Fortran order, i fastest) and the raw
//    vertex iblank exactly as in the file, so a write/read round trip is exact;
//  - block level: StructuredBlock (cells, ghosts, cell-centred iblank), via to_structured_blocks and
//    from_structured_block, with the vertex <-> cell iblank rules of docs/plot3d.md.
// Errors in a file raise InputError naming the file and what was wrong.

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/binary_io.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

enum class Plot3dEncoding { ascii, binary };  // Fortran formatted / unformatted (or C stream)
enum class Plot3dPrecision { single, double_precision };

struct Plot3dFormat {
  Plot3dEncoding encoding = Plot3dEncoding::binary;
  bool record_markers = true;  // binary only: Fortran unformatted records (true) or a raw stream
  ByteOrder byte_order = ByteOrder::little;
  Plot3dPrecision precision = Plot3dPrecision::double_precision;  // binary only; ASCII reads as double
  bool multi_grid = true;  // a leading block count; false: exactly one block and no count
  bool iblank = false;     // an integer array after z in each block
  friend bool operator==(const Plot3dFormat&, const Plot3dFormat&) = default;
};
std::string describe(const Plot3dFormat& format);  // "binary, Fortran records, big-endian, ..."

struct Plot3dGridBlock {
  std::array<int, 3> dims{0, 0, 0};  // vertices per direction
  std::vector<double> x, y, z;       // dims[0]*dims[1]*dims[2] each, i fastest
  std::vector<int> iblank;           // same size, or empty when the file has none
};

struct Plot3dGrid {
  std::vector<Plot3dGridBlock> blocks;
  Plot3dFormat format;  // as detected on reading
};

Plot3dGrid read_plot3d(const std::filesystem::path& file);
void write_plot3d(const std::filesystem::path& file, std::span<const Plot3dGridBlock> blocks,
                  const Plot3dFormat& format);

// File blocks -> StructuredBlocks named "<file stem>-<n>" (n 1-based in the file), indices
// first_index, first_index + 1, ..., source = the file path, ghosts extrapolated. Cell iblank from
// vertex iblank: a cell is a hole (0) if any of its 8 vertices is 0, else a fringe (-1) if any vertex is
// negative, else active (1); without iblank every cell is active. Geometry is not validated here.
std::vector<StructuredBlock> to_structured_blocks(const Plot3dGrid& grid, const std::filesystem::path& file,
                                                  int first_index = 0);
// Vertex iblank from cell iblank: 1 if any interior cell around the vertex is active, else -1 if any is
// a fringe, else 0 (only vertices wholly surrounded by holes are blanked).
Plot3dGridBlock from_structured_block(const StructuredBlock& block, bool with_iblank);

// Reads a grid file and returns its blocks, each geometry-validated (InputError on a bad cell).
std::vector<StructuredBlock> read_plot3d_grid(const std::filesystem::path& file, int first_index = 0);
void write_plot3d_grid(const std::filesystem::path& file, std::span<const StructuredBlock> blocks,
                       const Plot3dFormat& format);

}  // namespace freeflight::grid
