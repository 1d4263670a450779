#pragma once
// The one dispatch of the flow kernels (DESIGN.md "Performance principles"): f(i, j, k) for every index of
// a box, i innermost. The backend is OpenMP on the host: the (k, j) pairs are split among the threads of
// the team (collapse(2)), so that a grid one or two cells thick in k still feeds every thread, and each
// i-line runs on one thread, contiguous in memory. A device backend takes the same kernels later: a
// kernel is a function of its index and of plain views and parameter structs (no owning containers), and
// every index is computed by the same operations whatever the team size, so results do not depend on
// the thread count.
//
// Only for kernels whose indices are independent (each writes its own entries). Called from outside a
// parallel region: the loop makes the team.

#include "core/index_box.hpp"

namespace freeflight::exec {

template <class F>
void for_each(const IndexBox& box, F&& f) {
  const int i0 = box.lo[0], i1 = box.hi[0];
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j)
      for (int i = i0; i < i1; ++i) f(i, j, k);
}

// f(j, k) for every i-line of the box (the kernel walks i itself: a line's recurrence, a line buffer).
template <class F>
void for_each_line(const IndexBox& box, F&& f) {
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j) f(j, k);
}

}  // namespace freeflight::exec
