#include "flow/flux_kernel.hpp"

#include "core/for_each.hpp"
#include "flow/gas.hpp"
#include "flow/lanes.hpp"
#include "flow/muscl.hpp"
#include "flow/roe.hpp"
#include "flow/steger_warming.hpp"

namespace freeflight::flow {

namespace {

inline Vec5 load5(const double* p, std::int64_t cs) { return {p[0], p[cs], p[2 * cs], p[3 * cs], p[4 * cs]}; }

// Steger-Warming's faces, one at a time.
template <Limiter L>
void steger_warming_face_fluxes(const FaceFluxViews& v, const FluxParams& prm, const IndexBox& faces) {
  const ArrayLayout& cl = v.w.layout;
  const ArrayLayout& fl = v.flux.layout;
  const std::int64_t wcs = cl.stride_comp();
  const std::int64_t step = v.d == 0 ? 1 : (v.d == 1 ? cl.stride_j() : cl.stride_k());
  const std::int64_t acs = v.area.layout.stride_comp();
  const std::int64_t fcs = fl.stride_comp();
  const double* w = v.w.data;
  const double* area = v.area.data;
  const double* g = v.gflux.data;
  double* out = v.flux.data;
  exec::for_each(faces, [=](int i, int j, int k) {
    const double* wr_p = w + cl.offset(i, j, k);  // the cell on the face's high side
    const Vec5 wll = load5(wr_p - 2 * step, wcs);
    const Vec5 wl = load5(wr_p - step, wcs);
    const Vec5 wr = load5(wr_p, wcs);
    const Vec5 wrr = load5(wr_p + step, wcs);
    Vec5 left, right;
    muscl_face_states<L, double>(wll.data(), wl.data(), wr.data(), wrr.data(), left.data(), right.data());
    const std::int64_t o = fl.offset(i, j, k);
    const Face f{{area[o], area[o + acs], area[o + 2 * acs]}, g[o]};
    const Vec5 fx = steger_warming_flux(left, right, f, prm);
    for (int c = 0; c < 5; ++c) out[o + c * fcs] = fx[c];
  });
}

// The Roe flux of face (i, j, k) and, with T = Lanes, of the faces after it along i (flow/lanes.hpp):
// MUSCL states, first order where they would leave physics, Roe. wr_p is the face's high-side cell in
// component 0 of W; area, g, out are the face's entries in component 0 of their arrays.
struct RoeLineViews {
  std::int64_t step, wcs, acs, fcs;  // cell offset along d; component strides of W, S, F
  FluxParams prm;
};
template <Limiter L, class T>
inline void roe_faces(const RoeLineViews& v, const double* wr_p, const double* area, const double* g,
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
  roe_flux_of<T>(left, right, load_lanes<T>(area), load_lanes<T>(area + v.acs),
                 load_lanes<T>(area + 2 * v.acs), load_lanes<T>(g), v.prm, fx);
  for (int c = 0; c < 5; ++c) store_lanes(out + c * v.fcs, fx[c]);
}

// Roe's faces line by line: each i-line's faces a register at a time (consecutive i are consecutive in
// every array), the line's tail one face at a time, by the same operations.
template <Limiter L>
void roe_face_fluxes(const FaceFluxViews& v, const FluxParams& prm, const IndexBox& faces) {
  const ArrayLayout& cl = v.w.layout;
  const ArrayLayout& fl = v.flux.layout;
  const RoeLineViews rv{v.d == 0 ? 1 : (v.d == 1 ? cl.stride_j() : cl.stride_k()), cl.stride_comp(),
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
      roe_faces<L, Lanes>(rv, w + oc + i, area + of + i, g + of + i, out + of + i);
    for (; i < count; ++i) roe_faces<L, double>(rv, w + oc + i, area + of + i, g + of + i, out + of + i);
  });
}

template <Scheme S>
void with_limiter(const FaceFluxViews& v, Limiter limiter, const FluxParams& prm, const IndexBox& faces) {
  switch (limiter) {
    case Limiter::van_albada:
      if constexpr (S == Scheme::roe)
        return roe_face_fluxes<Limiter::van_albada>(v, prm, faces);
      else
        return steger_warming_face_fluxes<Limiter::van_albada>(v, prm, faces);
    case Limiter::minmod:
      if constexpr (S == Scheme::roe)
        return roe_face_fluxes<Limiter::minmod>(v, prm, faces);
      else
        return steger_warming_face_fluxes<Limiter::minmod>(v, prm, faces);
    case Limiter::first_order:
      if constexpr (S == Scheme::roe)
        return roe_face_fluxes<Limiter::first_order>(v, prm, faces);
      else
        return steger_warming_face_fluxes<Limiter::first_order>(v, prm, faces);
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
