#include "flow/operator_reuse.hpp"

namespace freeflight::flow {

std::uint64_t blanking_signature(const FlowBlock& fb) {
  const auto n = fb.cells();
  const GhostedArray<int>& ib = fb.grid.iblank();
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64-bit offset basis
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        h ^= std::uint64_t(std::uint32_t(ib(i, j, k)));
        h *= 1099511628211ull;  // FNV prime
      }
  return h;
}

double rhs_norm_squared(const FlowBlock& fb) {
  const auto n = fb.cells();
  double s = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (int c = 0; c < 5; ++c) s += fb.rhs(i, j, k, c) * fb.rhs(i, j, k, c);
  return s;
}

BuildReason OperatorReuse::decide(std::size_t b, std::size_t blocks, const OperatorReusePolicy& policy, int m,
                                  const OperatorInputs& inputs, double norm2) {
  if (m_blocks.size() != blocks) m_blocks.assign(blocks, Block{});
  Block& s = m_blocks[b];

  // Like with like: R's norm at a steady step's first sub-iteration against the previous step's, -G's at
  // a later sub-iteration against the one before it in the same step.
  bool stalled = false;
  if (policy.rebuild_on_stall > 0.0) {
    double ref = -1.0;
    if (m > 0 && s.prev_m == m - 1)
      ref = s.prev_norm2;
    else if (m == 0 && !inputs.unsteady)
      ref = s.step_norm2;
    const double r = policy.rebuild_on_stall;
    stalled = ref >= 0.0 && !(norm2 < r * r * ref);  // squared norms; a NaN norm is a stall
    s.prev_norm2 = norm2;
    s.prev_m = m;
    if (m == 0) s.step_norm2 = norm2;
  }

  BuildReason why = BuildReason::reuse;
  if (!s.valid)
    why = s.built_once ? BuildReason::invalidated : BuildReason::first;
  else if (inputs.blanking != s.inputs.blanking)
    why = BuildReason::blanking;
  else if (!(inputs == s.inputs))
    why = BuildReason::coefficients;
  else if (s.age >= policy.rebuild_every)
    why = BuildReason::every;
  else if (stalled)
    why = BuildReason::stall;

  if (why == BuildReason::reuse) {
    ++s.age;
    ++m_reuses;
  } else {
    s.valid = true;
    s.built_once = true;
    s.inputs = inputs;
    s.age = 1;
    ++m_builds;
  }
  return why;
}

void OperatorReuse::invalidate() {
  for (Block& s : m_blocks) {
    s.valid = false;
    s.step_norm2 = s.prev_norm2 = -1.0;
    s.prev_m = -1;
  }
}

}  // namespace freeflight::flow
