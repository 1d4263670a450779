#pragma once
// Test helper: a block whose interior vertex (i, j, k) sits at f(i, j, k), ghosts extrapolated.

#include <string>

#include "grid/structured_block.hpp"

namespace freeflight::grid::testing {

template <class F>
StructuredBlock mapped_block(std::array<int, 3> cells, F&& f, std::string name = "test") {
  StructuredBlock b(name, 0, cells, "test:" + name);
  for_each_index(b.vertex_box(), [&](int i, int j, int k) { b.set_vertex(i, j, k, f(i, j, k)); });
  extrapolate_ghost_vertices(b);
  return b;
}

}  // namespace freeflight::grid::testing
