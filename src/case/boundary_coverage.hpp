#pragma once
// Every boundary face of a block must be covered by exactly one boundary condition or block-to-block
// interface patch: a face left open or covered twice ran with pressures off by up to 74 % (and with
// interfaces, an open face would silently keep whatever its ghosts held). This finds the first such spot,
// as a rectangle of cells on one face, for the deck to report. A periodic region counts once, as a
// condition (it becomes an interface of the block with itself); an interface counts on the side it
// receives on, so a deck interface between A and B is one entry for A and one for B.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "flow/boundary.hpp"
#include "grid/block_interface.hpp"

namespace freeflight::deck {

// What covers a face cell: a boundary region or an interface patch, by its index in its list.
struct CoverItem {
  enum class Source { region, interface } source = Source::region;
  std::size_t index = 0;
  friend bool operator==(const CoverItem&, const CoverItem&) = default;
};

struct CoverageProblem {
  enum class Kind { uncovered, covered_twice } kind = Kind::uncovered;
  flow::Side side = flow::Side::imin;
  // The two index directions along the face (0, 1, 2 = i, j, k), ascending, with 1-based inclusive
  // cell ranges of the rectangle found.
  std::array<int, 2> dirs{1, 2};
  std::array<int, 2> lo{1, 1}, hi{1, 1};
  // For covered_twice: the two items, regions before interfaces, each list in its order.
  CoverItem first, second;
};

// The first face rectangle of a block of `cells` left uncovered by `regions` and `interfaces` (the
// interface entries whose receiving block is this one; their `block` is not looked at), else the first
// covered twice; nothing when every face cell has exactly one. Faces are visited imin, imax, ..., kmax.
std::optional<CoverageProblem> find_coverage_problem(
    const std::array<int, 3>& cells, const std::vector<flow::BoundaryRegion>& regions,
    const std::vector<grid::BlockInterface>& interfaces = {});

// Only the first rectangle covered twice (the open cells may yet be joined by automatic connection).
std::optional<CoverageProblem> find_covered_twice(const std::array<int, 3>& cells,
                                                  const std::vector<flow::BoundaryRegion>& regions,
                                                  const std::vector<grid::BlockInterface>& interfaces = {});

// The face cells of one face that nothing covers yet: what automatic connection may join (a face with a
// condition is never joined). open[b * na + a] for the cell a along dirs[0], b along dirs[1] (0-based).
struct OpenFace {
  flow::Side side = flow::Side::imin;
  std::array<int, 2> dirs{1, 2};
  int na = 0, nb = 0;
  std::vector<char> open;
  bool any() const;
};
std::array<OpenFace, 6> open_faces(const std::array<int, 3>& cells,
                                   const std::vector<flow::BoundaryRegion>& regions,
                                   const std::vector<grid::BlockInterface>& interfaces = {});

// "face imin (i = 1): cells j 1..25, k 1..2 have no boundary condition or interface" or, with the
// regions' locations region_where[r] ("file:line") and the interfaces' origins, "... are covered twice: by
// regions 2 (a.toml:20) and 4 (a.toml:31)", "... by region 2 (a.toml:20) and the interface of
// a.toml:40", "... by the interface of a.toml:40 and an automatic interface".
std::string describe(const CoverageProblem& p, const std::array<int, 3>& cells,
                     const std::vector<std::string>& region_where,
                     const std::vector<grid::BlockInterface>& interfaces = {});

}  // namespace freeflight::deck
