// CGNS patches as freeflight boundary regions: the SIDS BCType's kind, overridden by the deck's choice for
// the family or the BC name, and an InputError for a patch with no kind.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "coupling/cgns_boundary_kinds.hpp"

namespace freeflight::coupling {
namespace {

using flow::BcKind;
using grid::Side;

grid::CgnsGrid patched_grid() {
  grid::CgnsGrid g;
  g.blocks.emplace_back("Z", 0, std::array{4, 3, 2});
  g.blocks.emplace_back("Y", 1, std::array{2, 2, 2});
  g.patches = {{0, Side::jmin, {{0, 0, 0}, {4, 1, 2}}, "wall", "BCWallViscous", ""},
               {0, Side::imin, {{0, 0, 0}, {1, 3, 2}}, "in", "BCInflowSupersonic", ""},
               {1, Side::imax, {{1, 0, 0}, {2, 2, 2}}, "other", "BCFarfield", ""},
               {0, Side::imax, {{3, 0, 0}, {4, 3, 2}}, "out", "BCGeneral", "Exit"},
               {0, Side::kmin, {{0, 0, 0}, {4, 3, 1}}, "side", "BCSymmetryPlane", ""}};
  return g;
}

TEST(CgnsBoundaryKinds, SidsTypesMapToKinds) {
  EXPECT_EQ(bc_kind_of_cgns("BCWallInviscid"), BcKind::tangent_wall);
  EXPECT_EQ(bc_kind_of_cgns("BCWallViscousIsothermal"), BcKind::tangent_wall);
  EXPECT_EQ(bc_kind_of_cgns("BCSymmetryPlane"), BcKind::symmetry);
  EXPECT_EQ(bc_kind_of_cgns("BCFarfield"), BcKind::farfield);
  EXPECT_EQ(bc_kind_of_cgns("BCInflowSupersonic"), BcKind::supersonic_inflow);
  EXPECT_EQ(bc_kind_of_cgns("BCOutflowSupersonic"), BcKind::extrapolation);
  EXPECT_EQ(bc_kind_of_cgns("BCSymmetryPolar"), BcKind::polar_axis);
  EXPECT_EQ(bc_kind_of_cgns("BCGeneral"), std::nullopt);
  EXPECT_EQ(bc_kind_of_cgns("FamilySpecified"), std::nullopt);
}

TEST(CgnsBoundaryKinds, DeckChoicesOverrideTheBcType) {
  const grid::CgnsGrid g = patched_grid();
  // The family's entry wins over the name's; the name's over the BCType.
  const std::map<std::string, BcKind> overrides = {
      {"Exit", BcKind::extrapolation}, {"out", BcKind::farfield}, {"side", BcKind::tangent_wall}};
  const std::vector<flow::BoundaryRegion> r = cgns_boundary_regions(g, 0, overrides, "g.cgns");
  ASSERT_EQ(r.size(), 4u);  // zone 1's patch is not zone 0's
  EXPECT_EQ(r[0].kind, BcKind::tangent_wall);
  EXPECT_EQ(r[0].side, Side::jmin);
  EXPECT_EQ(r[0].cells, (IndexBox{{0, 0, 0}, {4, 1, 2}}));
  EXPECT_EQ(r[1].kind, BcKind::supersonic_inflow);
  EXPECT_EQ(r[2].kind, BcKind::extrapolation);
  EXPECT_EQ(r[3].kind, BcKind::tangent_wall);
}

TEST(CgnsBoundaryKinds, PatchWithoutAKindIsAnInputError) {
  try {
    cgns_boundary_regions(patched_grid(), 0, {}, "g.cgns");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "CGNS file g.cgns: zone 1 'Z', ZoneBC/out: BCType BCGeneral (family 'Exit') has no freeflight kind: "
        "give one in the deck for its family 'Exit' or name 'out'");
  }
}

}  // namespace
}  // namespace freeflight::coupling
