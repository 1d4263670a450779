#pragma once
// Block-to-block halos (DESIGN.md "The time step in phases", "Parallelism"): which ghost cell (or ghost
// vertex) of which local block takes its value from which donor cell (vertex), built once from global
// data that every rank holds alike, so that the ranks at both ends of a message agree on its layout
// without telling each other.
//
// A ghost at layer l outside a patch maps (grid::IndexTransform) to the donor's cell l layers inside. A
// donor thinner than the halo (one cell normal to the face, a thin split piece) puts the image outside
// its interior: the plan then follows the donor's own interface that covers that ghost, and so on, until
// an interior cell (vertex) is reached; a chain that ends on a physical boundary's ghost or on no
// interface is refused (std::invalid_argument naming the blocks and indices).
//
// Donors on this rank are copied directly; donors on another rank are packed into one message per rank
// pair, in the order of the global interface list and, within an entry, of the ghost box (i fastest):
// the order both ranks derive.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/ghosted_array.hpp"
#include "core/vec3.hpp"
#include "grid/block_interface.hpp"
#include "grid/structured_block.hpp"
#include "parallel/block_distribution.hpp"
#include "parallel/halo_exchange.hpp"

namespace freeflight::flow {

// What a plan fills: the cell arrays (W, dQ: interior cells, grid::block_ghosts layers) or the vertex
// array (interior vertices, the same ghost layers, the periodic translation added).
enum class HaloKind { cells, vertices };

// A value in one of this rank's blocks: `block` its position among the local blocks
// (BlockDistribution::local), `at` its ArrayLayout::offset in the plan's arrays.
struct HaloPoint {
  std::uint32_t block = 0;
  std::int64_t at = 0;
};

struct HaloCopy {
  HaloPoint to, from;
  Vec3 shift{};  // added to every component (vertices: the translations along the chain; cells: zero)
};

// The traffic with one peer rank: what this rank sends (donors here) and receives (ghosts here), each
// in the order of the message.
struct HaloPeer {
  int rank = 0;
  std::vector<HaloPoint> send;
  std::vector<HaloPoint> recv;
  std::vector<Vec3> recv_shift;  // per recv entry
};

struct HaloPlan {
  HaloKind kind = HaloKind::cells;
  int ranks = 1;                 // of the distribution the plan was built for
  std::size_t local_blocks = 0;  // the blocks this rank owns
  std::vector<HaloCopy> local;   // donor and receiver on this rank
  std::vector<HaloPeer> peers;   // in increasing rank
  std::size_t ghosts() const;    // ghost values this rank receives (local and remote)
};

// The plan of this rank. `cells` holds every block's interior cells (global, in block order),
// `interfaces` every receiver entry of the run (global, in a fixed order), `dist` who owns which block.
// Throws std::invalid_argument for an entry naming a block that does not exist, a transform that is not
// proper, or a ghost that resolves to no interior cell (vertex).
HaloPlan build_halo_plan(HaloKind kind, std::span<const std::array<int, 3>> cells,
                         std::span<const grid::BlockInterface> interfaces,
                         const parallel::BlockDistribution& dist);

// The two receiver entries that make direction `dir` of block `block` (of `cells` interior cells)
// periodic: its low face takes the cells inside its high face and the other way round. `period` is the
// position of the high face minus that of the low face (vertex n_dir minus vertex 0); the low side's
// ghost vertices are the high side's minus it.
std::vector<grid::BlockInterface> periodic_interfaces(int block, const std::array<int, 3>& cells, int dir,
                                                      const Vec3& period);
// A block periodic in all three directions (a box of flow repeating in space): periodic_interfaces of
// every direction, each period the block's vertex n_d minus its vertex 0.
std::vector<grid::BlockInterface> periodic_in_every_direction(int block, const grid::StructuredBlock& grid);

// A plan with its message buffers, carried out on one array per local block (views in local order, all
// of the plan's kind: 5 comps for W and dQ, 3 for vertices).
// A default BlockHalos has no interfaces (fits any blocks: single blocks, tests). A throw on one rank
// between start and finish leaves its peers waiting: the callers agree on failures after the step.
class BlockHalos {
 public:
  BlockHalos() = default;
  explicit BlockHalos(HaloPlan plan);
  const HaloPlan& plan() const { return m_plan; }

  // Packs and posts the remote values, then copies the local ones (which overlaps the messages).
  void start(std::span<const ArrayView<double>> arrays, int tag);
  // Waits for the remote values and writes them into the ghosts.
  void finish(std::span<const ArrayView<double>> arrays);
  void exchange(std::span<const ArrayView<double>> arrays, int tag) {
    start(arrays, tag);
    finish(arrays);
  }

 private:
  HaloPlan m_plan;
  std::vector<parallel::HaloMessage> m_messages;  // one per peer, sized once
  parallel::HaloExchange m_exchange;
};

// Message tags of the flow halos (distinct from parallel/'s point-to-point tags).
inline constexpr int halo_tag_w = 1301;
inline constexpr int halo_tag_dq = 1302;
inline constexpr int halo_tag_vertices = 1303;

}  // namespace freeflight::flow
