// The bytes per interior cell of every array a flow block holds (flow::FlowBlock, its grid and metrics),
// from a real initialised box of N^3 cells: each array's allocated storage over N^3. bench-memory prints
// it beside the measured slope of peak RSS over cells.
//   block_bytes [N]   (default 64)
#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "case/memory_estimate.hpp"
#include "flow/flow_block.hpp"
#include "grid/generators.hpp"

using namespace freeflight;

namespace {

struct Row {
  std::string name;
  std::string shape;  // components x points, the points' layout
  double bytes = 0.0;
};

std::string layout_text(const ArrayLayout& l) {
  const int g = 2 * l.ghosts;  // ghost layers on both sides
  return fmt::format("{} x ({}+{}) x ({}+{}) x ({}+{})", l.ncomp, l.n[0], g, l.n[1], g, l.n[2], g);
}

template <class T>
Row row(const std::string& name, const GhostedArray<T>& a) {
  return {name, layout_text(a.layout()) + fmt::format(", {} B each", sizeof(T)),
          double(a.storage().capacity() * sizeof(T))};
}

template <class T>
Row row(const std::string& name, const LargeVector<T>& v) {
  return {name, fmt::format("{} entries, {} B each", v.size(), sizeof(T)), double(v.capacity() * sizeof(T))};
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 64;
  grid::BoxParams p;
  p.cells = {n, n, n};
  flow::FlowBlock fb;
  fb.grid = grid::make_box(p);
  flow::initialise_block(fb, Vec5{1.0, 0.5, 0.0, 0.0, 1.0 / 1.4}, 1.4);

  const char* dirs[] = {"i", "j", "k"};
  std::vector<Row> rows = {row("grid vertices", fb.grid.vertices()), row("grid iblank", fb.grid.iblank()),
                           row("metrics volume", fb.metrics.volume),
                           row("metrics cell_centroid", fb.metrics.cell_centroid)};
  for (int d = 0; d < 3; ++d)
    rows.push_back(row(fmt::format("metrics face_area[{}]", dirs[d]), fb.metrics.face_area[d]));
  rows.push_back(row("vertices0", fb.vertices0));
  for (int d = 0; d < 3; ++d) rows.push_back(row(fmt::format("gflux[{}]", dirs[d]), fb.gflux[d]));
  rows.push_back(row("grid_velocity", fb.grid_velocity));
  rows.push_back(row("q", fb.q));
  rows.push_back(row("w", fb.w));
  rows.push_back(row("q_n", fb.q_n));
  rows.push_back(row("q_nm1", fb.q_nm1));
  rows.push_back(row("res", fb.res));
  rows.push_back(row("rhs", fb.rhs));
  rows.push_back(row("dq", fb.dq));
  rows.push_back(row("dt", fb.dt));
  for (int d = 0; d < 3; ++d) rows.push_back(row(fmt::format("face_flux[{}]", dirs[d]), fb.face_flux[d]));
  for (int d = 0; d < 3; ++d)
    rows.push_back(row(fmt::format("jac_plus[{}] (Block5f)", dirs[d]), fb.jac_plus[d]));
  for (int d = 0; d < 3; ++d)
    rows.push_back(row(fmt::format("jac_minus[{}] (Block5f)", dirs[d]), fb.jac_minus[d]));
  rows.push_back(row("diag (Block5f)", fb.diag));

  const double cells = double(n) * n * n;
  double total = 0.0;
  fmt::print("arrays of one flow block of {}^3 = {:.0f} cells (bytes allocated / interior cells)\n", n,
             cells);
  fmt::print("| array | layout | B per cell |\n|---|---|---|\n");
  for (const Row& r : rows) {
    fmt::print("| {} | {} | {:.1f} |\n", r.name, r.shape, r.bytes / cells);
    total += r.bytes;
  }
  fmt::print("| total | | {:.1f} |\n", total / cells);
  fmt::print(
      "deck::flow_block_bytes (check's estimate, with a checkpoint's two copies of Q): {:.1f} B per cell\n",
      deck::flow_block_bytes({n, n, n}) / cells);
  return 0;
}
