#include "parallel/block_gather.hpp"

#include <exception>

#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::parallel {

namespace {

constexpr int tag_size = 7201, tag_data = 7202;

}  // namespace

void gather_blocks_to_root(const BlockDistribution& d,
                           const std::function<std::vector<double>(std::size_t)>& produce,
                           const std::function<void(std::size_t, std::span<const double>)>& consume) {
  std::exception_ptr err;
  const bool root = d.rank == 0;
  for (std::size_t b = 0; b < d.blocks(); ++b) {
    const int owner = d.owner[b];
    if (owner != d.rank && !root) continue;
    std::vector<double> data;
    bool have = true;
    if (owner == d.rank) {
      try {
        data = produce(b);
      } catch (...) {
        if (!err) err = std::current_exception();
        have = false;
      }
      if (!root) {
        // The size first (-1: the producer failed, nothing follows), then the data.
        double n = have ? double(data.size()) : -1.0;
        send(std::span<const double>(&n, 1), 0, tag_size);
        if (have) send(data, 0, tag_data);
        continue;
      }
    } else {
      double n = 0.0;
      receive(std::span<double>(&n, 1), owner, tag_size);
      have = n >= 0.0;
      if (have) {
        data.resize(static_cast<std::size_t>(n));
        receive(data, owner, tag_data);
      }
    }
    if (have && !err) {
      try {
        consume(b, data);
      } catch (...) {
        err = std::current_exception();
      }
    }
  }
  rethrow_first_error(err);
}

}  // namespace freeflight::parallel
