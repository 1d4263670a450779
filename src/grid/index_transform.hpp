#pragma once
// The relative index orientation of two point-matched blocks (CGNS's "Transform", thesis §2.2): vertex
// index a of block A is vertex b of block B with
//     b[axis[d]] = offset[axis[d]] + sign[d] * a[d],   d = 0, 1, 2,
// a signed permutation plus a shift. A proper orientation (determinant +1: both blocks right-handed) is
// one of 24; the other 24 (a mirror) cannot join two right-handed blocks.
//
// Cells are named by their lower corner vertex: cell a spans vertices a .. a + 1, so its image is the cell
// whose lower corner is the image's minimum corner (one less along every reversed direction). The map
// extends beyond the face, so a ghost cell (or ghost vertex) of A at layer l outside the face is the cell
// (vertex) of B at layer l inside it.

#include <array>
#include <vector>

namespace freeflight::grid {

struct IndexTransform {
  std::array<int, 3> axis{0, 1, 2};    // A's direction d runs along B's direction axis[d]
  std::array<int, 3> sign{1, 1, 1};    // +1: the same way, -1: reversed
  std::array<int, 3> offset{0, 0, 0};  // B's vertex index of A's vertex (0, 0, 0), in B's directions

  constexpr std::array<int, 3> vertex(const std::array<int, 3>& a) const {
    std::array<int, 3> b{};
    for (int d = 0; d < 3; ++d) b[axis[d]] = offset[axis[d]] + sign[d] * a[d];
    return b;
  }
  constexpr std::array<int, 3> cell(const std::array<int, 3>& a) const {
    std::array<int, 3> b{};
    for (int d = 0; d < 3; ++d) b[axis[d]] = offset[axis[d]] + sign[d] * a[d] - (sign[d] < 0 ? 1 : 0);
    return b;
  }
  // The map from B's indices back to A's.
  constexpr IndexTransform inverse() const {
    IndexTransform t;
    for (int d = 0; d < 3; ++d) {
      t.axis[axis[d]] = d;
      t.sign[axis[d]] = sign[d];
    }
    // a[d] = sign[d] (b[axis[d]] - offset[axis[d]]): A's offset along d is -sign[d] offset[axis[d]].
    for (int d = 0; d < 3; ++d) t.offset[d] = -sign[d] * offset[axis[d]];
    return t;
  }
  // B's direction and sense of A's direction d, as a signed 1-based number (CGNS: +-1, +-2, +-3).
  constexpr int cgns_code(int d) const { return sign[d] * (axis[d] + 1); }
  constexpr int determinant() const {
    // The permutation's parity times the product of the signs.
    int inversions = 0;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 3; ++q)
        if (axis[p] > axis[q]) ++inversions;
    return (inversions % 2 == 0 ? 1 : -1) * sign[0] * sign[1] * sign[2];
  }
  constexpr bool proper() const {
    const bool perm = axis[0] != axis[1] && axis[1] != axis[2] && axis[0] != axis[2] && axis[0] >= 0 &&
                      axis[1] >= 0 && axis[2] >= 0 && axis[0] < 3 && axis[1] < 3 && axis[2] < 3;
    return perm && determinant() == 1;
  }
  friend constexpr bool operator==(const IndexTransform&, const IndexTransform&) = default;
};

// The map that applies `first`, then `second`: compose(f, s).vertex(a) == s.vertex(f.vertex(a)) (and the
// same for cells). Chains a piece's indices to its parent's and on to a neighbour's.
constexpr IndexTransform compose(const IndexTransform& first, const IndexTransform& second) {
  IndexTransform r;
  for (int d = 0; d < 3; ++d) {
    r.axis[d] = second.axis[first.axis[d]];
    r.sign[d] = second.sign[first.axis[d]] * first.sign[d];
  }
  r.offset = second.vertex(first.vertex({0, 0, 0}));  // the image of the origin
  return r;
}

// The 24 proper orientations with zero offset, in a fixed order (identity first).
std::vector<IndexTransform> proper_orientations();

// The transform of a CGNS 1-to-1 connection: `transform` is CGNS's Transform vector (entry d = +-(B's
// direction + 1) that A's direction d runs along, the sign its sense) and begin_a, begin_b a matching pair
// of vertices (e.g. the first points of PointRange and PointRangeDonor), 0-based. The result may be
// improper (a left-handed zone); callers check proper(). Throws InputError when `transform` is not a
// signed permutation of (1, 2, 3).
IndexTransform from_cgns(std::array<int, 3> transform, std::array<int, 3> begin_a,
                         std::array<int, 3> begin_b);

}  // namespace freeflight::grid
