#pragma once
// One block of the flow solution: its grid (vertices, metrics), grid fluxes from the block's pose, the
// conserved state with two ghost layers, and the work arrays of the residual and implicit operator.
// Everything is sized once at set-up; a time step allocates nothing.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/block5.hpp"
#include "core/ghosted_array.hpp"
#include "flow/block5f.hpp"
#include "flow/boundary.hpp"
#include "flow/ghost_rules.hpp"
#include "flow/grid_motion.hpp"
#include "flow/halo_plan.hpp"
#include "grid/metrics.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::flow {

// The index directions whose faces carry flux: all three, or i and j alone in a block one cell thick
// between two symmetry planes (flow/planar.hpp), whose span faces' fluxes cancel.
enum class Span : std::uint8_t { three_d = 3, planar = 2 };

struct FlowBlock {
  grid::StructuredBlock grid;      // current vertices: pose.pose.apply(vertices0)
  grid::BlockMetrics metrics;      // of the current vertices
  GhostedArray<double> vertices0;  // the reference vertices (identity pose), ghosts included
  // What the metrics and grid fluxes move rigidly from (grid_motion.hpp), made when the block first moves
  // or rotates (a block that holds still keeps none: 240 bytes a cell).
  std::optional<RigidReference> reference;
  GridMotion motion;  // legacy recipe: begin_step without poses evaluates it (pose_of)
  GridPose pose;      // the pose and screw velocity the grid and gflux are at (block_pose.hpp)
  std::vector<BoundaryRegion> boundaries;
  GhostRules ghost_rules;  // the condition behind each boundary face, from `boundaries` (kept up to date
                           // by assemble_implicit)

  std::array<GhostedArray<double>, 3> gflux;  // x_t . S per face, 1 comp (discrete GCL, grid_motion.hpp)
  GhostedArray<double> grid_velocity;         // x_t at cell centroids, 3 comps (output only)

  GhostedArray<double> q;                         // conserved, 5 comps (interior meaningful)
  GhostedArray<double> w;                         // primitives, 5 comps, ghosts filled by boundary conditions
  GhostedArray<double> q_n;                       // Q at time level n
  GhostedArray<double> q_nm1;                     // Q at time level n - 1 (BDF2)
  GhostedArray<double> res;                       // residual sum of outgoing face fluxes, 5 comps
  GhostedArray<double> rhs;                       // right-hand side -G of the Newton system, 5 comps
  GhostedArray<double> dq;                        // Newton update, 5 comps; ghosts stay zero
  GhostedArray<double> dt;                        // local (or global) time step, 1 comp
  std::array<GhostedArray<double>, 3> face_flux;  // numerical fluxes, 5 comps, face layouts
  // The stored implicit operator, single precision (block5f.hpp). It has blocks for the interior faces and
  // cells only: no ghosts, which on a grid one cell thick would make it five times its size.
  std::array<LargeVector<Block5f>, 3> jac_plus;   // A+(W_L) per face, laid out by jac_faces[d]
  std::array<LargeVector<Block5f>, 3> jac_minus;  // A-(W_R) per face
  LargeVector<Block5f> diag;                      // inverses of the diagonal blocks per cell, by diag_cells
  std::array<ArrayLayout, 3> jac_faces;           // direction d's faces (n + e_d), ghosts 0
  ArrayLayout diag_cells;                         // the interior cells, ghosts 0
  // Set per Newton sub-iteration by refresh_spans (flow/planar.hpp); the residual, the operator and the
  // sweep of that sub-iteration all follow it.
  Span span = Span::three_d;
  // The free stream refresh_spans last looked at the faces with; empty until it looks, and again once
  // set_grid_pose moves the grid or changes its speeds (nothing else changes the faces during a run).
  std::optional<Vec5> span_looked_with;

  std::array<int, 3> cells() const { return grid.cells(); }
  int flux_directions() const { return static_cast<int>(span); }
};

// fb.reference, made now if there is none: the block must then still be at the identity pose (else
// std::logic_error), its vertices and metrics the reference ones.
const RigidReference& kept_reference(FlowBlock& fb);

// The face grid fluxes and cell grid velocities of `fb` at `p`, whose transform the metrics are already at;
// keeps the reference (kept_reference) when p rotates.
void update_grid_speeds(FlowBlock& fb, const GridPose& p);

// Sizes every array of `fb` for its grid (metrics computed, ghosts zero) and sets Q to `w_init` everywhere.
// The grid stays where it is (the reference vertices) and takes pose = pose_of(motion, 0): identity, with
// the legacy motion's grid speeds.
void initialise_block(FlowBlock& fb, const Vec5& w_init, double gamma);

// Collective when `vertex_halos` has peers. Every ghost vertex over a block-to-block interface (layers 1..2
// outside the patch) becomes the neighbour's vertex plus the interface's translation, then the metrics,
// vertices0 and grid fluxes are recomputed, so ghost cells have the neighbour's volumes and centroids.
// Call once, after initialise_block and before any motion (every block at the identity pose, else
// std::logic_error); the grid speeds are recomputed for each block's current pose.
// `vertex_halos` is a HaloKind::vertices plan of these blocks.
void connect_ghost_vertices(std::vector<FlowBlock>& blocks, BlockHalos& vertex_halos);

inline Vec5 get5(const GhostedArray<double>& a, int i, int j, int k) {
  return {a(i, j, k, 0), a(i, j, k, 1), a(i, j, k, 2), a(i, j, k, 3), a(i, j, k, 4)};
}
inline void put5(GhostedArray<double>& a, int i, int j, int k, const Vec5& v) {
  for (int c = 0; c < 5; ++c) a(i, j, k, c) = v[c];
}

}  // namespace freeflight::flow
