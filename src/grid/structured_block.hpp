#pragma once
// One structured block of a (possibly multi-block, overset, MPI-decomposed) grid: the vertices of
// ni x nj x nk hexahedral cells in 3-D, with two ghost layers on every face, a name and an index among
// the case's blocks, and a cell-centred iblank array.
//
// Index conventions (DESIGN.md "Flow solver"):
//  - cells (i, j, k), 0-based, interior 0..n-1, ghosts -2..-1 and n..n+1;
//  - vertices (i, j, k), 0-based, interior 0..n (n = cells + 1 per direction), ghosts -2..-1 and
//    n+1..n+2; vertex (i, j, k) is the lower corner of cell (i, j, k);
//  - the index directions (i, j, k) must form a right-handed system (positive cell volumes); user-facing
//    messages print 1-based cell indices, as Plot3D users expect.
//
// Ghost vertices are filled by linear extrapolation from the interior (extrapolate_ghost_vertices), so
// ghost cells have a geometry (volumes, centroids) that boundary conditions can use; block-to-block and
// periodic connectivity may overwrite them later with the neighbour's true vertices.

#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "core/ghosted_array.hpp"
#include "core/index_box.hpp"
#include "core/vec3.hpp"

namespace freeflight::grid {

// Ghost layers on every face of every block (MUSCL reaches two cells; DESIGN.md).
inline constexpr int block_ghosts = 2;

// Values of the cell-centred iblank array (stored as int). Plot3D uses 1 / 0 at vertices; freeflight
// extends it to cells and adds the overset receiver state:
//   iblank_active =  1: an ordinary computed cell;
//   iblank_hole   =  0: blanked (inside a solid body of another grid): neither computed nor a donor;
//   iblank_fringe = -1: a fringe (receiver) cell whose value is interpolated from a donor.
inline constexpr int iblank_active = 1;
inline constexpr int iblank_hole = 0;
inline constexpr int iblank_fringe = -1;

class StructuredBlock {
 public:
  StructuredBlock() = default;
  // A block of `cells` (each >= 1) with all vertices at the origin and every cell (ghosts included)
  // active. `source` names where the grid came from (a file path or a generator) for error messages.
  StructuredBlock(std::string name, int index, std::array<int, 3> cells, std::string source = {});

  const std::string& name() const { return m_name; }
  int index() const { return m_index; }  // position among all blocks of the case, 0-based
  const std::string& source() const { return m_source; }
  void set_source(std::string source) { m_source = std::move(source); }
  void set_name(std::string name) { m_name = std::move(name); }
  void set_index(int index) { m_index = index; }

  std::array<int, 3> cells() const { return m_cells; }
  std::array<int, 3> vertex_counts() const { return {m_cells[0] + 1, m_cells[1] + 1, m_cells[2] + 1}; }
  std::int64_t cell_count() const { return std::int64_t(m_cells[0]) * m_cells[1] * m_cells[2]; }
  IndexBox cell_box() const { return {{0, 0, 0}, m_cells}; }            // interior cells
  IndexBox vertex_box() const { return {{0, 0, 0}, vertex_counts()}; }  // interior vertices

  // Vertex coordinates: n = cells + 1, block_ghosts ghosts, 3 components (x, y, z).
  GhostedArray<double>& vertices() { return m_vertices; }
  const GhostedArray<double>& vertices() const { return m_vertices; }
  Vec3 vertex(int i, int j, int k) const {
    return {m_vertices(i, j, k, 0), m_vertices(i, j, k, 1), m_vertices(i, j, k, 2)};
  }
  void set_vertex(int i, int j, int k, const Vec3& x) {
    m_vertices(i, j, k, 0) = x.x;
    m_vertices(i, j, k, 1) = x.y;
    m_vertices(i, j, k, 2) = x.z;
  }

  // Cell-centred iblank: n = cells, block_ghosts ghosts, 1 component; values iblank_*.
  GhostedArray<int>& iblank() { return m_iblank; }
  const GhostedArray<int>& iblank() const { return m_iblank; }

 private:
  std::string m_name;
  int m_index = 0;
  std::string m_source;
  std::array<int, 3> m_cells{0, 0, 0};
  GhostedArray<double> m_vertices;
  GhostedArray<int> m_iblank;
};

// Fills every ghost vertex by linear extrapolation along the index direction out of the interior
// (x[-1] = 2 x[0] - x[1], x[-2] = 2 x[-1] - x[0]; i first, then j, then k, so edges and corners are
// filled too). Exact for an affine grid; ghost cells mirror the size of the boundary cells.
void extrapolate_ghost_vertices(StructuredBlock& block);

// "grid 'ramp' block 1 'ramp'": the prefix of every message about this block (1-based block number).
std::string describe(const StructuredBlock& block);

}  // namespace freeflight::grid
