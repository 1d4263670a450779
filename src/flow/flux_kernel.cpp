#include "flow/flux_kernel.hpp"

#include "core/for_each.hpp"
#include "flow/gas.hpp"
#include "flow/muscl.hpp"
#include "flow/roe.hpp"
#include "flow/steger_warming.hpp"

namespace freeflight::flow {

namespace {

inline Vec5 load5(const double* p, std::int64_t cs) { return {p[0], p[cs], p[2 * cs], p[3 * cs], p[4 * cs]}; }

inline bool physical(const Vec5& w) { return w[p_rho] > 0.0 && w[p_p] > 0.0; }

template <Scheme S>
inline Vec5 numerical_flux(const Vec5& wl, const Vec5& wr, const Face& f, const FluxParams& prm) {
  if constexpr (S == Scheme::roe)
    return roe_flux(wl, wr, f, prm);
  else
    return steger_warming_flux(wl, wr, f, prm);
}

template <Scheme S, Limiter L>
void face_fluxes_of(const FaceFluxViews& v, const FluxParams& prm, const IndexBox& faces) {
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
    Vec5 left = reconstruct<L>(wll, wl, wr);
    Vec5 right = reconstruct<L>(wrr, wr, wl);
    if (!physical(left) || !physical(right)) {  // first order where MUSCL would leave physics
      left = wl;
      right = wr;
    }
    const std::int64_t o = fl.offset(i, j, k);
    const Face f{{area[o], area[o + acs], area[o + 2 * acs]}, g[o]};
    const Vec5 fx = numerical_flux<S>(left, right, f, prm);
    for (int c = 0; c < 5; ++c) out[o + c * fcs] = fx[c];
  });
}

template <Scheme S>
void with_limiter(const FaceFluxViews& v, Limiter limiter, const FluxParams& prm, const IndexBox& faces) {
  switch (limiter) {
    case Limiter::van_albada:
      return face_fluxes_of<S, Limiter::van_albada>(v, prm, faces);
    case Limiter::minmod:
      return face_fluxes_of<S, Limiter::minmod>(v, prm, faces);
    case Limiter::first_order:
      return face_fluxes_of<S, Limiter::first_order>(v, prm, faces);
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
