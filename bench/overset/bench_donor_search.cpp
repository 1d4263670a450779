// Donor search (issue 9 "Performance": stencil walks <= 0.3 us per receiver on one core): a 64^3 wavy
// box, N receiver points moved a little every iteration (a moving grid's receivers between two steps)
// and located with the previous step's cell as hint; and the same points by the tree alone (the first
// assembly). Reports ns per receiver as the time per iteration / N (items_per_second inverted).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "grid/generators.hpp"
#include "overset/donor_locator.hpp"

using namespace freeflight;

namespace {

struct Setup {
  overset::OversetGrid grid;
  std::vector<Vec3> points;
  std::vector<Vec3> drift;  // per-receiver displacement per iteration: ~0.1 cell
  Setup() {
    grid::WavyBoxParams p;
    p.cells = {64, 64, 64};
    grid.block0 = grid::make_wavy_box(p);
    grid.metrics0 = grid::compute_metrics(grid.block0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.2, 0.8), v(-1.0, 1.0);
    const double h = 1.0 / 64;
    for (int n = 0; n < 4096; ++n) {
      // x = s0 + 0.2 s1 + ..., so an interior s lattice point is inside the grid.
      const Vec3 s{u(rng), u(rng), u(rng)};
      points.push_back({s.x + 0.2 * s.y, s.y + 0.2 * s.z, s.z + 0.2 * s.x});
      drift.push_back(0.1 * h * Vec3{v(rng), v(rng), v(rng)});
    }
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void BM_WalkFromPreviousCell(benchmark::State& state) {
  const Setup& s = setup();
  const overset::DonorLocator loc(s.grid);
  const std::size_t n = std::size_t(state.range(0));
  std::vector<Vec3> points(s.points.begin(), s.points.begin() + std::ptrdiff_t(n));
  std::vector<std::optional<std::array<int, 3>>> hint(n);
  for (std::size_t r = 0; r < n; ++r)
    if (auto hit = loc.locate(points[r])) hint[r] = hit->cell;
  int iter = 0, lost = 0;
  for (auto _ : state) {
    // Back and forth, so that the points stay inside over any number of iterations.
    const double sign = (iter++ / 8) % 2 == 0 ? 1.0 : -1.0;
    for (std::size_t r = 0; r < n; ++r) {
      points[r] += sign * s.drift[r];
      const auto hit = loc.locate(points[r], hint[r]);
      if (hit)
        hint[r] = hit->cell;
      else
        ++lost;
      benchmark::DoNotOptimize(hit);
    }
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
  state.counters["ns_per_receiver"] = benchmark::Counter(
      double(state.iterations()) * double(n), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["lost"] = lost;
}
BENCHMARK(BM_WalkFromPreviousCell)->Arg(1024)->Arg(4096);

void BM_TreeSearchWithoutHint(benchmark::State& state) {
  const Setup& s = setup();
  const overset::DonorLocator loc(s.grid);
  const std::size_t n = std::size_t(state.range(0));
  for (auto _ : state)
    for (std::size_t r = 0; r < n; ++r) benchmark::DoNotOptimize(loc.locate(s.points[r]));
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
  state.counters["ns_per_receiver"] = benchmark::Counter(
      double(state.iterations()) * double(n), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TreeSearchWithoutHint)->Arg(4096);

void BM_BuildTree(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) benchmark::DoNotOptimize(overset::DonorLocator(s.grid));
}
BENCHMARK(BM_BuildTree)->Unit(benchmark::kMillisecond);

}  // namespace
