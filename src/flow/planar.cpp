#include "flow/planar.hpp"

#include <array>

namespace freeflight::flow {

namespace {

// The coordinate axis the k-face (i, j, k) lies across (its other two area components zero), or -1.
int axis_of(const GhostedArray<double>& area, int i, int j, int k) {
  for (int a = 0; a < 3; ++a)
    if (area(i, j, k, a) != 0.0 && area(i, j, k, (a + 1) % 3) == 0.0 && area(i, j, k, (a + 2) % 3) == 0.0)
      return a;
  return -1;
}

bool symmetry_planes(FlowBlock& fb) {
  const auto n = fb.cells();
  fb.ghost_rules.update(fb.boundaries, n);
  for (const Side side : {Side::kmin, Side::kmax})
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::optional<BcKind> rule = fb.ghost_rules.at(side, {i, j, 0});
        if (!rule || *rule != BcKind::symmetry) return false;
      }
  return true;
}

}  // namespace

Span span_of(FlowBlock& fb, const Vec5& freestream) {
  const auto n = fb.cells();
  if (n[2] != 1 || !symmetry_planes(fb)) return Span::three_d;
  const std::array<GhostedArray<double>, 3>& s = fb.metrics.face_area;
  const int a = axis_of(s[2], 0, 0, 0);
  if (a < 0 || freestream[1 + a] != 0.0) return Span::three_d;
  for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i) {
      if (axis_of(s[2], i, j, 0) != a || axis_of(s[2], i, j, 1) != a) return Span::three_d;
      if (s[2](i, j, 0, a) != s[2](i, j, 1, a)) return Span::three_d;
      if (fb.gflux[2](i, j, 0, 0) != 0.0 || fb.gflux[2](i, j, 1, 0) != 0.0) return Span::three_d;
    }
  for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i <= n[0]; ++i)
      if (s[0](i, j, 0, a) != 0.0) return Span::three_d;
  for (int j = 0; j <= n[1]; ++j)
    for (int i = 0; i < n[0]; ++i)
      if (s[1](i, j, 0, a) != 0.0) return Span::three_d;
  return Span::planar;
}

int span_axis(const FlowBlock& fb) { return axis_of(fb.metrics.face_area[2], 0, 0, 0); }

void refresh_spans(std::vector<FlowBlock>& blocks, const Numerics& num, const Vec5& freestream) {
  for (FlowBlock& fb : blocks) {
    if (!num.two_dimensional) {
      fb.span = Span::three_d;
      fb.span_looked_with.reset();
      continue;
    }
    // The look reads every span face; a steady run's faces and free stream never change, a pinned
    // flight's free stream does every step.
    if (fb.span_looked_with && *fb.span_looked_with == freestream) continue;
    fb.span = span_of(fb, freestream);
    fb.span_looked_with = freestream;
  }
}

}  // namespace freeflight::flow
