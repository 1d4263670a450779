#pragma once
// Every boundary face of a block must be covered by exactly one condition (periodic included; block
// interfaces will count once they exist): a face left open or covered twice ran with pressures off by up
// to 74 %. This finds the first such spot, as a rectangle of cells on one face, for the deck to report.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "flow/boundary.hpp"

namespace freeflight::deck {

struct CoverageProblem {
  enum class Kind { uncovered, covered_twice } kind = Kind::uncovered;
  flow::Side side = flow::Side::imin;
  // The two index directions along the face (0, 1, 2 = i, j, k), ascending, with 1-based inclusive
  // cell ranges of the rectangle found.
  std::array<int, 2> dirs{1, 2};
  std::array<int, 2> lo{1, 1}, hi{1, 1};
  // For covered_twice: the two regions (0-based indices into the list), first < second.
  std::size_t first = 0, second = 0;
};

// The first face rectangle of a block of `cells` left uncovered by `regions`, else the first covered
// twice; nothing when every face cell has exactly one condition. Faces are visited imin, imax, ..., kmax.
std::optional<CoverageProblem> find_coverage_problem(const std::array<int, 3>& cells,
                                                     const std::vector<flow::BoundaryRegion>& regions);

// "face imin (i = 1): cells j 1..25, k 1..2 have no boundary condition" or, with the regions' locations
// where[r] ("file:line"), "... are covered twice: by regions 2 (a.toml:20) and 4 (a.toml:31)".
std::string describe(const CoverageProblem& p, const std::array<int, 3>& cells,
                     const std::vector<std::string>& where);

}  // namespace freeflight::deck
