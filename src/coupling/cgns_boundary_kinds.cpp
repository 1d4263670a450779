#include "coupling/cgns_boundary_kinds.hpp"

#include <fmt/core.h>

#include "core/error.hpp"

namespace freeflight::coupling {

std::optional<flow::BcKind> bc_kind_of_cgns(std::string_view t) {
  using flow::BcKind;
  struct Entry {
    std::string_view type;
    BcKind kind;
  };
  static constexpr Entry table[] = {
      {"BCWall", BcKind::tangent_wall},
      {"BCWallInviscid", BcKind::tangent_wall},
      {"BCWallViscous", BcKind::tangent_wall},
      {"BCWallViscousHeatFlux", BcKind::tangent_wall},
      {"BCWallViscousIsothermal", BcKind::tangent_wall},
      {"BCSymmetryPlane", BcKind::symmetry},
      {"BCFarfield", BcKind::farfield},
      {"BCInflow", BcKind::farfield},
      {"BCInflowSubsonic", BcKind::farfield},
      {"BCOutflow", BcKind::farfield},
      {"BCOutflowSubsonic", BcKind::farfield},
      {"BCInflowSupersonic", BcKind::supersonic_inflow},
      {"BCOutflowSupersonic", BcKind::extrapolation},
      {"BCExtrapolate", BcKind::extrapolation},
      {"BCSymmetryPolar", BcKind::polar_axis},
      {"BCDegenerateLine", BcKind::polar_axis},
  };
  for (const Entry& e : table)
    if (e.type == t) return e.kind;
  return std::nullopt;
}

std::vector<flow::BoundaryRegion> cgns_boundary_regions(const grid::CgnsGrid& grid, int zone,
                                                        const std::map<std::string, flow::BcKind>& overrides,
                                                        const std::string& file) {
  std::vector<flow::BoundaryRegion> out;
  for (const grid::CgnsBoundaryPatch& p : grid.patches) {
    if (p.zone != zone) continue;
    std::optional<flow::BcKind> kind;
    if (const auto f = overrides.find(p.family); !p.family.empty() && f != overrides.end())
      kind = f->second;
    else if (const auto n = overrides.find(p.name); n != overrides.end())
      kind = n->second;
    else
      kind = bc_kind_of_cgns(p.bc_type);
    if (!kind)
      throw InputError(
          fmt::format("CGNS file {}: zone {} '{}', ZoneBC/{}: BCType {}{} has no freeflight kind: give one "
                      "in the deck for "
                      "its {}",
                      file, zone + 1, grid.blocks.at(std::size_t(zone)).name(), p.name, p.bc_type,
                      p.family.empty() ? "" : fmt::format(" (family '{}')", p.family),
                      p.family.empty() ? fmt::format("name '{}'", p.name)
                                       : fmt::format("family '{}' or name '{}'", p.family, p.name)));
    out.push_back({*kind, p.side, p.cells});
  }
  return out;
}

}  // namespace freeflight::coupling
