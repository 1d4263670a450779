#pragma once
// Boundary conditions as data (DESIGN.md "Flow solver"; thesis §2.1.3): each a kind and a region of one
// block face given by index ranges, applied by a switch outside the hot loops. A condition fills the two
// ghost layers of primitive states next to its region; the residual then treats every face alike.

#include <array>
#include <limits>
#include <string_view>
#include <vector>

#include "core/block5.hpp"
#include "core/enum_names.hpp"
#include "core/ghosted_array.hpp"
#include "core/index_box.hpp"
#include "core/vec3.hpp"
#include "grid/block_face.hpp"

namespace freeflight::flow {

enum class BcKind {
  tangent_wall,       // zero normal velocity relative to the (moving) wall: mirror of the relative velocity
  farfield,           // characteristic, Riemann invariants with the normal velocity relative to the grid
  supersonic_inflow,  // free stream in both ghost layers
  extrapolation,      // zeroth-order extrapolation of the boundary cell (supersonic outflow)
  symmetry,           // mirror plane (for the Euler equations the same ghost states as a tangent wall)
  periodic,           // the deck's name for a self-interface with a translation (grid::BlockInterface);
                      // never a region of the flow solver: apply_boundary refuses it (std::logic_error)
  polar_axis,         // a face collapsed to a line (the axis of a body of revolution, a sphere's pole)
  overset,            // an outer boundary that receives from other grids (overset/): the cells next to it
                      // are receivers; its ghosts repeat the boundary cell (zeroth order), never read by a
                      // solving cell's stencil
};
std::string_view to_string(BcKind k);
inline constexpr EnumName<BcKind> bc_kind_names[] = {{BcKind::tangent_wall, "tangent_wall"},
                                                     {BcKind::farfield, "farfield"},
                                                     {BcKind::supersonic_inflow, "supersonic_inflow"},
                                                     {BcKind::extrapolation, "extrapolation"},
                                                     {BcKind::symmetry, "symmetry"},
                                                     {BcKind::periodic, "periodic"},
                                                     {BcKind::polar_axis, "polar_axis"},
                                                     {BcKind::overset, "overset"}};
constexpr std::span<const EnumName<BcKind>> enum_names(BcKind) { return bc_kind_names; }

// Faces are named by grid::Side (grid/block_face.hpp), shared with block-to-block interfaces.
using grid::Side;
using grid::side_dir;
using grid::side_is_high;
std::string_view to_string(Side s);

struct BoundaryRegion {
  BcKind kind = BcKind::farfield;
  Side side = Side::imin;
  // Interior cells (0-based, hi exclusive) whose face on `side` the condition covers; the range along the
  // side's own direction is ignored.
  IndexBox cells;
  // The body whose loads this region's faces count in (coupling's body index, 0-based); -1: in none.
  // Only wall regions carry loads (flow/surface_loads.hpp).
  int body = -1;

  friend bool operator==(const BoundaryRegion&, const BoundaryRegion&) = default;
};

// Everything the conditions need from the block, as plain views (no grid types in kernels).
struct BcContext {
  ArrayView<double> w;                                      // primitives, 5 comps, cells with ghosts
  std::array<ArrayView<const double>, 3> area;              // face area vectors per direction, 3 comps
  std::array<ArrayView<const double>, 3> gflux;             // grid flux x_t . S per direction, 1 comp
  std::array<int, 3> n{0, 0, 0};                            // interior cells
  Vec5 freestream{};                                        // primitive free stream
  double gamma = std::numeric_limits<double>::quiet_NaN();  // set from the run's (solver.cpp)
};

// The boundary face of a region's cell: outward unit normal and outward normal grid speed x_t . n.
struct OutwardFace {
  Vec3 n;
  double at = 0.0;
};
// `f` is the face index (n_d on the high side, 0 on the low side).
OutwardFace outward_face(const ArrayView<const double>& area, const ArrayView<const double>& gflux,
                         const std::array<int, 3>& f, bool high);

// The Jacobian dQ_g/dQ_i of the first ghost layer's conserved state with respect to the adjacent
// interior cell's, for the conditions whose ghost is a function of that cell alone (wall and symmetry
// reflection, extrapolation). Both rules are affine in Q, so the Jacobian is constant and exact. Returns
// false for the others: far field (a nonlinear characteristic state, held fixed in the implicit operator),
// supersonic inflow (constant ghost: zero Jacobian), periodic (an interface: its ghosts belong to another
// cell, whose dQ arrives by exchange).
bool ghost_jacobian(BcKind kind, const OutwardFace& face, Block5& dqg_dqi);

// Fills the ghost layers of one region. Throws std::logic_error for BcKind::periodic, which is an
// interface (flow/halo_plan.hpp), not a condition.
void apply_boundary(const BoundaryRegion& region, const BcContext& ctx);

// apply_boundary of a symmetry region on a span side (kmin, kmax) of a planar block (flow/planar.hpp),
// whose span faces lie across coordinate axis `axis` with no grid flux: the outward normal is +-e_axis
// and a_t zero exactly, so the mirror image is the cell's state with its axis velocity negated, the same
// values apply_boundary computes from the face (up to the sign of a zero). Without a face's normal to
// form per ghost it costs a copy; on a grid one cell thick these ghosts are four per cell.
void apply_span_mirror(const BoundaryRegion& region, const BcContext& ctx, int axis);

// The characteristic far-field state at a face of outward unit normal n and outward normal grid speed
// a_t, from the interior state wi and the free stream winf (thesis §2.1.3).
Vec5 farfield_state(const Vec5& wi, const Vec5& winf, const Vec3& n, double at, double gamma);

}  // namespace freeflight::flow
