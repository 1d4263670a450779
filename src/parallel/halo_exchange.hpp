#pragma once
// Non-blocking exchange of packed halo buffers with neighbour ranks (DESIGN.md "Parallelism"): one
// message each way per peer rank, posted at once so that the caller can compute while they travel, then
// finished. It knows nothing of what the doubles mean; the caller packs and unpacks them in an order both
// ranks derive from global data (flow/halo_plan.hpp).

#include <memory>
#include <span>
#include <vector>

namespace freeflight::parallel {

// What goes to and comes from one peer rank. `recv` must be sized by the caller (both sides know the
// count from the plan).
struct HaloMessage {
  int peer = 0;
  std::vector<double> send;
  std::vector<double> recv;
};

class HaloExchange {
 public:
  HaloExchange();
  ~HaloExchange();  // finishes what is still in flight (a throw between post and finish must not leave
                    // MPI writing into freed buffers)
  HaloExchange(const HaloExchange&) = delete;
  HaloExchange& operator=(const HaloExchange&) = delete;
  HaloExchange(HaloExchange&&) noexcept;
  HaloExchange& operator=(HaloExchange&&) noexcept;

  // Posts a receive and a send per message (tag shared by all); returns at once. The buffers must stay
  // untouched until finish(). No messages: no MPI call (serial runs need no MPI at all).
  void post(std::span<HaloMessage> messages, int tag);
  // Waits until every posted transfer is complete; the recv buffers then hold the peers' data.
  void finish();
  bool in_flight() const;

 private:
  struct Requests;
  std::unique_ptr<Requests> m_requests;
};

}  // namespace freeflight::parallel
