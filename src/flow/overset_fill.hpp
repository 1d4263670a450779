#pragma once
// Overset receivers in the flow solver (DESIGN.md "Overset assembly", "The time step in phases"): the
// interior cells that an assembly (overset/) made receivers take Q interpolated from donor cells of other
// blocks, inside fill_ghosts, after the physical conditions and the block-to-block halos (a donor stencil
// may use the first ghost layer) and before a second halo exchange (a receiver may lie under another
// block's ghosts). Receivers and holes are not solved: their residual is not formed and their dQ stays 0
// (explicit fringes; solver.hpp "active" cells). Orphans take the mean of their active face neighbours.
//
// The flow layer knows nothing of the assembly: coupling/ turns it into the run-wide receiver list below,
// the same on every rank, and build_overset_fill_plan keeps this rank's part. On several ranks a donor's
// owner evaluates the stencil (sum of weights times Q from W of the 8 cells) and sends one 5-vector per
// receiver: one packed message per rank pair and fill, in the order of the run-wide list.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "flow/flow_block.hpp"
#include "parallel/block_distribution.hpp"
#include "parallel/halo_exchange.hpp"

namespace freeflight::flow {

// One receiver of the run (every rank holds the same list, in the same order); blocks are the run's
// pieces (global indices, as in BlockDistribution).
struct RunReceiver {
  std::uint32_t block = 0;
  std::array<int, 3> cell{0, 0, 0};
  bool orphan = false;  // no donor: filled from active face neighbours
  std::uint32_t donor_block = 0;
  std::array<int, 3> base{0, 0,
                          0};  // donor cell base + (a, b, c) carries weights[a + 2b + 4c] (may be ghosts)
  std::array<double, 8> weights{};
};

// A cell uncovered since the previous step (a hole then, not now): every time level (Q, Q^n, Q^{n-1})
// interpolated from the donor's same level, or from the active face neighbours without a donor. The
// grids may have moved between the levels: each level has its stencil in the donor block, found where
// the grids were at that level's time — `base`/`weights` [0] for Q (the donor's current state), [1] for
// Q^n and Q^{n-1}.
struct RunFreshCell {
  std::uint32_t block = 0;
  std::array<int, 3> cell{0, 0, 0};
  bool has_donor = false;
  std::uint32_t donor_block = 0;
  std::array<std::array<int, 3>, 2> base{};
  std::array<std::array<double, 8>, 2> weights{};
};

struct OversetFillPlan {
  std::vector<RunReceiver> local;    // receiver and donor on this rank (local block indices)
  std::vector<RunReceiver> orphans;  // orphans on this rank (local block indices)
  struct Peer {
    int rank = 0;
    std::vector<RunReceiver> send;  // stencils this rank evaluates for the peer (donor_block local)
    std::vector<RunReceiver> recv;  // receivers here that the peer's message fills, in order (block local)
  };
  std::vector<Peer> peers;  // in increasing rank
};

// This rank's part of the run-wide list. Throws std::invalid_argument for a block out of range.
OversetFillPlan build_overset_fill_plan(std::span<const RunReceiver> receivers,
                                        const parallel::BlockDistribution& dist);

class OversetFill {
 public:
  OversetFill() = default;
  explicit OversetFill(OversetFillPlan plan);
  const OversetFillPlan& plan() const { return m_plan; }
  bool empty() const;  // no receivers on any rank's side of this rank (nothing to do here)

  // Collective when the plan has peers: Q and W of every receiver of this rank's blocks from their donors'
  // W (ghosts filled), then the orphans from their active interior face neighbours (left as they are when
  // there is none). Every stencil reads W as it was before this fill (a stencil that reaches a receiver
  // sees its previous value), so the result depends neither on the list order nor on the rank count.
  // Throws std::out_of_range for a stencil outside its donor's ghost layers.
  void fill(std::vector<FlowBlock>& blocks, double gamma);

 private:
  OversetFillPlan m_plan;
  std::vector<parallel::HaloMessage> m_messages;
  parallel::HaloExchange m_exchange;
};

// Collective: every time level of the fresh cells (run-wide list, same on every rank) from their donors
// (a ghost member of a stencil takes the levels of its nearest interior cell, the index clamped into the
// block: ghosts hold no time levels) or, without a donor, the mean of their active interior face
// neighbours (left as they are when there is none); W of each cell from its new Q. Every donor value is
// taken before any cell is written. Call after the new iblank is in place and before begin_step.
void initialise_fresh_cells(std::vector<FlowBlock>& blocks, std::span<const RunFreshCell> fresh,
                            const parallel::BlockDistribution& dist, double gamma);

inline constexpr int overset_tag_fill = 1311;
inline constexpr int overset_tag_fresh = 1312;

}  // namespace freeflight::flow
