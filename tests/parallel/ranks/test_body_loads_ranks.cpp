// The body loads reduced over the ranks of the run (1, 2, 3: CTest runs this binary under each) equal
// bit for bit those of one rank holding every piece (coupling/body_loads.hpp: per-piece sums merged, then
// added in piece order).
#include <gtest/gtest.h>

#include <cmath>

#include "../../flow/multiblock_test_grids.hpp"
#include "coupling/body_loads.hpp"
#include "flow/gas.hpp"
#include "grid/generators.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {
namespace {

constexpr double gam = 1.4;

// The ramp cut into six pieces (two of them turned), the walls of even pieces in body 0, of odd ones in
// body 1.
flow::testing::CutCase six_piece_ramp() {
  using flow::BcKind;
  using flow::testing::Piece;
  grid::RampParams rp;
  rp.cells = {30, 12, 2};
  std::vector<Piece> p;
  const int ic[4] = {0, 9, 20, 30}, jc[3] = {0, 5, 12};
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 3; ++a) p.push_back({{{ic[a], jc[b], 0}, {ic[a + 1], jc[b + 1], 2}}});
  p[1].axis = {1, 0, 2};
  p[1].sign = {1, -1, 1};
  flow::testing::CutCase c =
      flow::testing::cut(grid::make_ramp(rp), p,
                         {BcKind::supersonic_inflow, BcKind::extrapolation, BcKind::tangent_wall,
                          BcKind::tangent_wall, BcKind::symmetry, BcKind::symmetry});
  for (std::size_t q = 0; q < c.boundaries.size(); ++q)
    for (flow::BoundaryRegion& r : c.boundaries[q])
      if (r.kind == BcKind::tangent_wall) r.body = int(q % 2);
  return c;
}

std::vector<flow::WallLoads> loads_on(const flow::testing::CutCase& c, const parallel::BlockDistribution& d) {
  flow::testing::LocalRun r =
      flow::testing::set_up(c, d, flow::freestream_primitive(2.0, 0.0, 0.0, gam), gam);
  FlowBlockSet set;
  set.distribution = d;
  for (flow::FlowBlock& fb : r.blocks) {
    // A pressure field of many digits, so that any change of summation order shows.
    for_each_index(fb.w.layout().with_ghosts(), [&](int i, int j, int k) {
      const Vec3 x = fb.metrics.centroid(i, j, k);
      fb.w(i, j, k, flow::p_p) = 0.7 + 0.3 * std::sin(3.1 * x.x) * std::cos(1.7 * x.y) + 0.01 * x.z;
    });
    set.local.push_back(std::move(fb));
  }
  const Vec3 pts[2] = {{0.25, 0.0, 0.05}, {-0.3, 0.7, 0.0}};
  return reduce_body_loads(set, 2, 1.0 / gam, pts);
}

TEST(BodyLoadsRanks, AnyRankCountGivesTheOneRankLoadsBitForBit) {
  const flow::testing::CutCase c = six_piece_ramp();
  const std::vector<flow::WallLoads> ref = loads_on(c, flow::testing::one_rank(c));
  const std::vector<flow::WallLoads> got = loads_on(
      c, parallel::distribute_blocks(flow::testing::cell_counts(c), parallel::size(), parallel::rank()));
  double mismatches = 0.0;
  for (std::size_t b = 0; b < 2; ++b)
    if (!(got[b].force == ref[b].force) || !(got[b].moment == ref[b].moment) || got[b].area != ref[b].area)
      mismatches += 1.0;
  EXPECT_EQ(parallel::sum(mismatches), 0.0) << "on " << parallel::size() << " ranks";
  EXPECT_GT(norm(ref[0].force), 1e-3);
  EXPECT_GT(norm(ref[1].force), 1e-3);
}

}  // namespace
}  // namespace freeflight::coupling
