#pragma once
// Overset (Chimera) assembly of a set of grids at given poses in frame C (DESIGN.md "Overset assembly";
// thesis §2.2), repeated every step for moving grids. Works on grids, poses and iblank only.
//
// assemble(poses):
//  1. boxes: every superblock's bounding box in C, to find which grid / superblock pairs can overlap;
//  2. hole cut: interior cells whose centres lie inside (or on) another superblock's closed body surface
//     (its wall patches triangulated and capped, plus the closing surfaces) become holes;
//  3. overlap minimisation (options.minimise_overlap): a cell whose centre lies in a cell of another
//     superblock that is not a hole and wins (higher priority, or equal priority and a smaller volume)
//     would rather receive, provided the winner's stencil lies in its deep field (field cells
//     fringe_layers away from any non-solving cell, so that both grids' fringes find field donors);
//     cells next to `overlap` patches (the outer boundaries of near-body grids) receive, fringe_layers
//     deep;
//  4. fringes: of the cells that do not solve, those within fringe_layers cells (along one index
//     direction, across block-to-block interfaces) of a solving cell are receivers, the rest holes; the
//     fringe_layers layers of cells next to a hole of step 2 never solve;
//  5. donor search for every receiver in the other superblocks' grids (a tree search, then stencil walks
//     from the previous step's donor, or coordinate lines in a rectilinear grid): a grid of the receiver's
//     own assembly (its super dynamic group, else its rigid body) before any other, so that a store's
//     grids interpolate among themselves alike at every attitude in a background; then the best stencil
//     has field cells only (then the finer, or higher priority, donor); a stencil with receivers in it is
//     taken when there is nothing better and counted; a stencil with a hole or an unusable ghost is never
//     taken. No stencil: an orphan;
//  6. fresh cells: holes at the previous assemble() that are not holes now, each with a donor when one
//     exists, for the flow solver to initialise at every time level.
// Every rank holds every grid and computes the same assembly (deterministic: grid order, then cells in
// k, j, i order), so the receivers and donors are numbered alike on every rank.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/ghosted_array.hpp"
#include "core/rigid_transform.hpp"
#include "core/vec3.hpp"
#include "grid/block_interface.hpp"
#include "overset/overset_grid.hpp"
#include "overset/tri_surface.hpp"

namespace freeflight::overset {

struct AssemblyOptions {
  int fringe_layers = 2;                // the MUSCL stencil reaches two cells
  bool minimise_overlap = true;         // step 3 (implicit hole cutting by cell volume, as ADflow does)
  double on_surface_tolerance = 1e-10;  // SolidBody's, relative to the body's size
  bool cap_open_surfaces = true;        // close open wall surfaces by capping their boundary loops
};

// A surface that closes a superblock's body in addition to (or instead of) capping (deck: a closing
// surface), in the reference coordinates of that superblock's grids.
struct ClosingSurface {
  int superblock = 0;
  TriSurface surface;
};

struct Donor {
  int grid = -1;                     // the donor grid (index into the assembler's grids)
  std::array<int, 3> base{0, 0, 0};  // cell base + (a, b, c) carries weights[a + 2b + 4c]; may be a ghost
  std::array<double, 8> weights{};
};

struct Receiver {
  int grid = 0;
  std::array<int, 3> cell{0, 0, 0};
  Vec3 position{};  // the cell centre in C
  Donor donor;      // valid unless orphan
  bool orphan = false;
  int non_field_members = 0;     // receivers among the stencil's 8 cells (0 for a clean stencil)
  bool partial_stencil = false;  // no grid offered a stencil free of holes: the hole members' weights are 0,
                                 // the others' renormalised (a fin-body junction)
};

struct FreshCell {
  int grid = 0;
  std::array<int, 3> cell{0, 0, 0};
  bool has_donor = false;
  Donor donor;  // at the current poses
  // The same donor grid's stencils for the time levels the flow solver keeps, each at the poses the grids
  // had at that level's time, since the grids moved since: [0] for Q^n (the previous assemble()'s
  // poses), [1] for Q^{n-1} (the one before). Without those poses (the first assemblies of a process), or
  // where the cell's centre then lay outside that grid, the current stencil `donor`.
  std::array<Donor, 2> level;
};

struct AssemblyStats {
  std::int64_t holes = 0, receivers = 0, orphans = 0, fresh = 0, stencils_with_receivers = 0,
               partial_stencils = 0;
};

// Wall seconds of the phases, summed over assemble() calls.
struct AssemblyTimes {
  double boxes = 0, hole_cut = 0, overlap = 0, fringes = 0, donor_search = 0;
  long assemblies = 0;
  std::int64_t donor_searches = 0;  // receivers and fresh cells searched (for per-receiver costs)
};

struct Assembly {
  // Per grid, cells with grid::block_ghosts ghosts: grid::iblank_active / _fringe (receiver) / _hole.
  // Ghosts over block-to-block interfaces carry the neighbour's value; other ghosts iblank_active.
  std::vector<GhostedArray<int>> iblank;
  std::vector<Receiver> receivers;  // grid order, then cells in k, j, i order
  std::vector<FreshCell> fresh;     // since the previous assemble(); empty at the first
  AssemblyStats stats;
};

// The grids of each superblock, in grid order. Throws std::invalid_argument when a superblock's grids
// move with different bodies.
std::vector<std::vector<int>> superblock_members(std::span<const OversetGrid> grids);

// The Assembler constructor's checks of the hierarchy and the body surfaces (every superblock's closes),
// without the donor trees: for the checks before a run.
void check_bodies(std::span<const OversetGrid> grids, std::span<const ClosingSurface> closing,
                  const AssemblyOptions& options);

class Assembler {
 public:
  // Builds each superblock's closed body surface (wall_surface + capping + closing surfaces), the solid
  // bodies and every grid's donor tree, once. `interfaces`: the block-to-block interfaces between the
  // grids (receiver entries, grid indices). Throws std::invalid_argument when a superblock's grids have
  // different bodies, or a body surface cannot be closed (naming the superblock's first grid).
  Assembler(std::vector<OversetGrid> grids, std::vector<grid::BlockInterface> interfaces,
            std::vector<ClosingSurface> closing, AssemblyOptions options);
  ~Assembler();
  Assembler(Assembler&&) noexcept;
  Assembler& operator=(Assembler&&) noexcept;

  // poses[g]: grid g's pose in C (reference -> C). The result stays valid until the next call.
  const Assembly& assemble(std::span<const RigidTransform> poses);

  const std::vector<OversetGrid>& grids() const;
  const AssemblyTimes& times() const;
  const AssemblyOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace freeflight::overset
