#pragma once
// Fringes of the overset assembly (steps 3 and 4 of assembly.hpp): the cell neighbourhoods of a set of
// grids across their block-to-block interfaces (ghost cells mapped to the neighbour's interior cells,
// two layers deep), the marks of the cut (field, hole, never-solving), the deep field that may win an
// overlap, and the final iblank: non-solving cells near a solving one receive, the others are holes.

#include <array>
#include <climits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "core/ghosted_array.hpp"
#include "grid/block_interface.hpp"
#include "overset/overset_grid.hpp"

namespace freeflight::overset {

using Cell = std::array<int, 3>;

// Marks before the fringes: a field candidate, a hole of the body cut, or a cell that never solves (next
// to an overlap patch or a cut hole, or beaten in the overlap) but may receive.
inline constexpr int mark_field = 0;
inline constexpr int mark_hole = 1;
inline constexpr int mark_forced = 2;

// A stencil member that has no value (over an overlap patch, beyond the ghost layers).
inline constexpr int invalid_value = INT_MIN;

class CellNeighbours {
 public:
  CellNeighbours() = default;
  // Keeps a reference: `grids` must outlive it. Ghosts (layers 1..block_ghosts) over interfaces map to
  // the neighbour's cell at the same depth (the first layer's for a neighbour thinner than that);
  // ghosts over `overlap` patches have no value; all other ghosts stand for their interior mirror image.
  CellNeighbours(std::span<const OversetGrid> grids, std::span<const grid::BlockInterface> interfaces);

  // arr[h] at cell c of grid h as a stencil member sees it, or invalid_value.
  int member_value(int h, const Cell& c, const std::vector<GhostedArray<int>>& arr) const;

  // The cell s steps from c along direction d, across interfaces (nullopt at other boundaries).
  std::optional<std::pair<int, Cell>> step(int g, Cell c, int d, int s) const;

  // Whether pred(grid, cell) holds for a cell within `layers` steps of c along one index direction.
  template <class P>
  bool near(int g, const Cell& c, int layers, P&& pred) const {
    // Most cells lie `layers` or more inside their block: every step stays in it (no interface to follow).
    const std::array<int, 3> n = m_grids[std::size_t(g)].cells();
    if (c[0] >= layers && c[0] + layers < n[0] && c[1] >= layers && c[1] + layers < n[1] && c[2] >= layers &&
        c[2] + layers < n[2]) {
      for (int d = 0; d < 3; ++d)
        for (int sgn = -1; sgn <= 1; sgn += 2)
          for (int s = 1; s <= layers; ++s) {
            Cell t = c;
            t[std::size_t(d)] += sgn * s;
            if (pred(g, t)) return true;
          }
      return false;
    }
    for (int d = 0; d < 3; ++d)
      for (int sgn = -1; sgn <= 1; sgn += 2)
        for (int s = 1; s <= layers; ++s) {
          const auto t = step(g, c, d, sgn * s);
          if (!t) break;
          if (pred(t->first, t->second)) return true;
        }
    return false;
  }

  // Ghosts over interfaces take the neighbour's value of arr.
  void copy_over_interfaces(std::vector<GhostedArray<int>>& arr) const;

  // The grids other than g whose cells g's ghosts stand for (its interface neighbours), ascending: a
  // decision on g's cell neighbourhoods reads only their arrays and g's.
  const std::vector<int>& linked_grids(int g) const { return m_linked[std::size_t(g)]; }

 private:
  struct Link {
    int grid = 0;
    Cell cell{0, 0, 0};  // an interior cell of `grid`
  };
  std::span<const OversetGrid> m_grids;
  std::vector<GhostedArray<int>> m_code;  // per grid: a code (< 0) or an index into m_links[g]
  std::vector<std::vector<Link>> m_links;
  std::vector<std::vector<int>> m_linked;
};

// A per-grid decision on marks kept between assemblies: grid g's output holds while g's marks and its
// linked grids' are those it was made from (a pinned store's grids, step after step, among themselves).
struct KeptByMarks {
  std::vector<GhostedArray<int>> marks;   // the marks each grid's output was made from
  std::vector<GhostedArray<int>> output;  // per grid
  // Per grid: whether its kept output holds for `marks` (its own and its linked grids' unchanged).
  std::vector<char> reusable(const CellNeighbours& nb, const std::vector<GhostedArray<int>>& marks) const;
};

// Marks the field cells within `layers` of a cut hole (along one index direction, across interfaces)
// and within `layers` of an overlap patch (from that face inward) as never solving.
// With `kept`, a grid whose marks and linked grids' marks are those of the last call takes that call's
// result (the same, bit for bit), and `kept` is brought up to this call.
void mark_never_solving(std::span<const OversetGrid> grids, const CellNeighbours& nb, int layers,
                        std::vector<GhostedArray<int>>& marks, KeptByMarks* kept = nullptr);

// 1 for field cells with no non-field cell within `layers` along an index direction, else 0: of grid g
// (its cells' neighbours across interfaces are its superblock's), and of every grid.
GhostedArray<int> deep_field_of(std::span<const OversetGrid> grids, const CellNeighbours& nb, int layers,
                                const std::vector<GhostedArray<int>>& marks, int g);
std::vector<GhostedArray<int>> deep_field(std::span<const OversetGrid> grids, const CellNeighbours& nb,
                                          int layers, const std::vector<GhostedArray<int>>& marks);

// The iblank of the marks: field cells active; other cells receivers when a field cell lies within
// `layers` of them along one index direction (cut holes never), else holes; ghosts over interfaces the
// neighbour's value, other ghosts active.
// `kept` as for mark_never_solving.
std::vector<GhostedArray<int>> fringe_iblank(std::span<const OversetGrid> grids, const CellNeighbours& nb,
                                             int layers, const std::vector<GhostedArray<int>>& marks,
                                             KeptByMarks* kept = nullptr);

}  // namespace freeflight::overset
