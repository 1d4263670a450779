// The non-blocking halo exchange: every rank sends each other rank a buffer that names sender, receiver
// and position, and receives exactly the peers' buffers (on one rank: no messages, no MPI call).
#include <gtest/gtest.h>

#include "parallel/halo_exchange.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::parallel {
namespace {

double value(int from, int to, std::size_t i) { return 1000.0 * from + 10.0 * to + double(i); }

TEST(HaloExchange, EveryPeerGetsItsBufferWhileTheCallerWorks) {
  const int me = rank(), n = size();
  std::vector<HaloMessage> msgs;
  for (int r = 0; r < n; ++r) {
    if (r == me) continue;
    HaloMessage m;
    m.peer = r;
    const std::size_t count = std::size_t(3 + r + me);  // both ends know the count
    for (std::size_t i = 0; i < count; ++i) m.send.push_back(value(me, r, i));
    m.recv.assign(count, -1.0);
    msgs.push_back(std::move(m));
  }
  HaloExchange ex;
  ex.post(msgs, 77);
  EXPECT_EQ(ex.in_flight(), n > 1);
  if (n > 1) {  // one exchange in flight at a time
    EXPECT_THROW(ex.post(msgs, 77), std::logic_error);
  }
  ex.finish();
  EXPECT_FALSE(ex.in_flight());
  for (const HaloMessage& m : msgs)
    for (std::size_t i = 0; i < m.recv.size(); ++i) EXPECT_EQ(m.recv[i], value(m.peer, me, i));
}

}  // namespace
}  // namespace freeflight::parallel
