#include "flow/flux_kernel.hpp"

#include "core/for_each.hpp"
#include "flow/gas.hpp"
#include "flow/lanes.hpp"
#include "flow/muscl.hpp"
#include "flow/roe.hpp"
#include "flow/steger_warming.hpp"

namespace freeflight::flow {

namespace {

// The flux of face (i, j, k) and, with T = Lanes, of the faces after it along i (flow/lanes.hpp): MUSCL
// states, first order where they would leave physics, then Roe or Steger-Warming. wr_p is the face's
// high-side cell in component 0 of W; area, g, out are the face's entries in component 0 of their arrays.
struct LineViews {
  std::int64_t step, wcs, acs, fcs;  // cell offset along d; component strides of W, S, F
  FluxParams prm;
};
template <Scheme S, Limiter L, class T>
inline void faces_at(const LineViews& v, const double* wr_p, const double* area, const double* g,
                     double* out) {
  T wll[5], wl[5], wr[5], wrr[5], left[5], right[5];
  for (int c = 0; c < 5; ++c) {
    const double* p = wr_p + c * v.wcs;
    wll[c] = load_lanes<T>(p - 2 * v.step);
    wl[c] = load_lanes<T>(p - v.step);
    wr[c] = load_lanes<T>(p);
    wrr[c] = load_lanes<T>(p + v.step);
  }
  muscl_face_states<L, T>(wll, wl, wr, wrr, left, right);
  T fx[5];
  const T sx = load_lanes<T>(area), sy = load_lanes<T>(area + v.acs), sz = load_lanes<T>(area + 2 * v.acs),
          gf = load_lanes<T>(g);
  if constexpr (S == Scheme::roe)
    roe_flux_of<T>(left, right, sx, sy, sz, gf, v.prm, fx);
  else
    steger_warming_flux_of<T>(left, right, sx, sy, sz, gf, v.prm, fx);
  for (int c = 0; c < 5; ++c) store_lanes(out + c * v.fcs, fx[c]);
}

// The faces line by line: each i-line's faces a register at a time (consecutive i are consecutive in
// every array), the line's tail one face at a time, by the same operations.
template <Scheme S, Limiter L>
void line_face_fluxes(const FaceFluxViews& v, const FluxParams& prm, const IndexBox& faces) {
  const ArrayLayout& cl = v.w.layout;
  const ArrayLayout& fl = v.flux.layout;
  const LineViews lv{v.d == 0 ? 1 : (v.d == 1 ? cl.stride_j() : cl.stride_k()), cl.stride_comp(),
                     v.area.layout.stride_comp(), fl.stride_comp(), prm};
  const double* w = v.w.data;
  const double* area = v.area.data;
  const double* g = v.gflux.data;
  double* out = v.flux.data;
  const int i0 = faces.lo[0], count = faces.hi[0] - faces.lo[0];
  constexpr int lanes = lane_count<Lanes>();
  exec::for_each_line(faces, [=](int j, int k) {
    const std::int64_t oc = cl.offset(i0, j, k), of = fl.offset(i0, j, k);
    int i = 0;
    for (; i + lanes <= count; i += lanes)
      faces_at<S, L, Lanes>(lv, w + oc + i, area + of + i, g + of + i, out + of + i);
    for (; i < count; ++i) faces_at<S, L, double>(lv, w + oc + i, area + of + i, g + of + i, out + of + i);
  });
}

template <Scheme S>
void with_limiter(const FaceFluxViews& v, Limiter limiter, const FluxParams& prm, const IndexBox& faces) {
  switch (limiter) {
    case Limiter::van_albada:
      return line_face_fluxes<S, Limiter::van_albada>(v, prm, faces);
    case Limiter::minmod:
      return line_face_fluxes<S, Limiter::minmod>(v, prm, faces);
    case Limiter::first_order:
      return line_face_fluxes<S, Limiter::first_order>(v, prm, faces);
  }
}

}  // namespace

void face_fluxes(const FaceFluxViews& v, Scheme scheme, Limiter limiter, const FluxParams& prm,
                 const IndexBox& faces) {
  if (faces.count() == 0) return;
  switch (scheme) {
    case Scheme::roe:
      return with_limiter<Scheme::roe>(v, limiter, prm, faces);
    case Scheme::steger_warming:
      return with_limiter<Scheme::steger_warming>(v, limiter, prm, faces);
  }
}

}  // namespace freeflight::flow
