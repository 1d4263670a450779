#include "parallel/halo_exchange.hpp"

#include <mpi.h>

#include <climits>
#include <stdexcept>

namespace freeflight::parallel {

struct HaloExchange::Requests {
  std::vector<MPI_Request> pending;
};

HaloExchange::HaloExchange() : m_requests(std::make_unique<Requests>()) {}

HaloExchange::HaloExchange(HaloExchange&&) noexcept = default;
HaloExchange& HaloExchange::operator=(HaloExchange&&) noexcept = default;

HaloExchange::~HaloExchange() {
  if (in_flight())
    MPI_Waitall(int(m_requests->pending.size()), m_requests->pending.data(), MPI_STATUSES_IGNORE);
}

bool HaloExchange::in_flight() const { return m_requests && !m_requests->pending.empty(); }

void HaloExchange::post(std::span<HaloMessage> messages, int tag) {
  if (!m_requests) m_requests = std::make_unique<Requests>();
  if (in_flight()) throw std::logic_error("HaloExchange::post: the previous exchange is not finished");
  if (messages.empty()) return;
  std::vector<MPI_Request>& req = m_requests->pending;
  req.reserve(2 * messages.size());
  for (HaloMessage& m : messages) {
    if (m.recv.size() > std::size_t(INT_MAX) || m.send.size() > std::size_t(INT_MAX))
      throw std::length_error("HaloExchange::post: a halo message over INT_MAX doubles");
    req.emplace_back();
    MPI_Irecv(m.recv.data(), int(m.recv.size()), MPI_DOUBLE, m.peer, tag, MPI_COMM_WORLD, &req.back());
  }
  for (HaloMessage& m : messages) {
    req.emplace_back();
    MPI_Isend(m.send.data(), int(m.send.size()), MPI_DOUBLE, m.peer, tag, MPI_COMM_WORLD, &req.back());
  }
}

void HaloExchange::finish() {
  if (!in_flight()) return;
  std::vector<MPI_Request>& req = m_requests->pending;
  MPI_Waitall(int(req.size()), req.data(), MPI_STATUSES_IGNORE);
  req.clear();
}

}  // namespace freeflight::parallel
