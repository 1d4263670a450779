#pragma once
// The boundary conditions of a CGNS grid's patches (grid/cgns_grid.hpp) as freeflight kinds: by the
// deck's choice for the patch's family or name first, else by the SIDS BCType (bc_kind_of_cgns).

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flow/boundary.hpp"
#include "grid/cgns_grid.hpp"

namespace freeflight::coupling {

// The kind of a SIDS BCType name: walls (BCWall, BCWallInviscid, BCWallViscous...) -> tangent_wall (an Euler
// solver slips along every wall), BCSymmetryPlane -> symmetry, BCFarfield and the subsonic or unspecified
// inflow and outflow types -> farfield, BCInflowSupersonic -> supersonic_inflow, BCOutflowSupersonic and
// BCExtrapolate -> extrapolation, BCSymmetryPolar and BCDegenerateLine -> polar_axis. Nothing for the
// types that need data freeflight does not read (BCGeneral, BCDirichlet, BCNeumann, UserDefined, ...).
std::optional<flow::BcKind> bc_kind_of_cgns(std::string_view bc_type);

// The regions of zone `zone`'s patches, in the file's order. `overrides` maps a family name or a BC_t
// node name to a kind; a family's entry wins over a name's, and either over the BCType. A patch with no
// kind is an InputError naming the file, the zone, the node and its BCType and family.
std::vector<flow::BoundaryRegion> cgns_boundary_regions(const grid::CgnsGrid& grid, int zone,
                                                        const std::map<std::string, flow::BcKind>& overrides,
                                                        const std::string& file);

}  // namespace freeflight::coupling
