#pragma once
// CGNS grid files (docs/case-reference.md "cgns"): the structured zones of a file's first base, their
// point-matched block-to-block connectivity (Zone1to1) and their boundary patches (ZoneBC with a
// PointRange), read through the CGNS mid-level library (Debian libcgns-dev, HDF5 or ADF files).
//
// Conventions: zone z of the base (1-based in the file) is block z - 1 of the result; every index here is
// 0-based as in grid/structured_block.hpp. A Zone1to1 node of zone A naming donor B becomes one
// BlockInterface receiver entry (block A, donor B, to_donor from PointRange, PointRangeDonor and
// Transform: CGNS's Index2 = T.(Index1 - Begin1) + Begin2 on vertices); a file that gives only one side of
// an interface gets the other side added (grid::reversed), so every interface has both entries. Patch and
// interface cells follow flow::BoundaryRegion: the boundary layer of interior cells under the face patch.
//
// Everything malformed or unsupported (no base, a 2-D base, an unstructured zone, coordinates other than
// CoordinateX/Y/Z, a general GridConnectivity node, a bad or left-handed Transform, a range that is not a
// face, a boundary condition by PointList) is an InputError naming the file, the zone and the node.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/index_box.hpp"
#include "grid/block_face.hpp"
#include "grid/block_interface.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::grid {

struct CgnsBoundaryPatch {
  int zone = 0;            // 0-based: the block of CgnsGrid::blocks
  Side side = Side::imin;  // the face the patch lies on
  IndexBox cells;          // the boundary layer of interior cells under the patch (flow::BoundaryRegion)
  std::string name;        // the BC_t node's name
  std::string bc_type;     // the SIDS BCType name ("BCWall", "BCFarfield", ...); for a FamilySpecified
                           // condition the family's FamilyBC type, or "FamilySpecified" when it has none
  std::string family;      // the FamilyName of the condition, empty when it has none
};

struct CgnsGrid {
  std::vector<StructuredBlock> blocks;     // one per zone, named by the zone, source = the file
  std::vector<BlockInterface> interfaces;  // receiver entries, both sides of every interface
  std::vector<CgnsBoundaryPatch> patches;  // in zone order, then the file's order of BC_t nodes
};

// Reads the first base of `file`; every block's ghost vertices are extrapolated and its geometry
// validated (InputError on a bad cell, as read_plot3d_grid).
CgnsGrid read_cgns_grid(const std::filesystem::path& file);

// The interfaces among the zones a case uses, renumbered to the case's blocks: block_of_zone[z] is the
// case's block index of zone z (0-based, as CgnsGrid::blocks), or -1 for a zone the case does not use.
// An interface with either side in an unused zone is left out (its face is then uncovered unless the
// deck covers it, which the coverage check reports).
std::vector<BlockInterface> interfaces_for_blocks(const CgnsGrid& grid, std::span<const int> block_of_zone);

// Writes `blocks` as the structured zones of one base (zone names = block names: unique, 1..32
// characters), `interfaces` as Zone1to1 nodes of their receiving zone (pass both sides of each interface,
// as a complete CGNS file has them) and `patches` as ZoneBC nodes with a vertex PointRange: bc_type must
// be a SIDS BCType name; a patch with a family gets BCType FamilySpecified, a FamilyName, and a Family_t
// of the base whose FamilyBC is bc_type. Written to <file>.tmp and renamed; a CGNS failure is a
// WriteError, data that do not fit (an interface naming a missing block) a RunError.
void write_cgns_grid(const std::filesystem::path& file, std::span<const StructuredBlock> blocks,
                     std::span<const BlockInterface> interfaces, std::span<const CgnsBoundaryPatch> patches);

}  // namespace freeflight::grid
