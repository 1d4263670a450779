#include "flow/solver.hpp"

#include <algorithm>
#include <cmath>

#include "core/for_each.hpp"
#include "flow/flux_kernel.hpp"
#include "flow/gas.hpp"
#include "flow/inverse_lanes.hpp"
#include "flow/lanes.hpp"
#include "flow/planar.hpp"
#include "flow/steger_warming.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::flow {

namespace {

constexpr std::array<int, 3> unit(int d) { return {d == 0 ? 1 : 0, d == 1 ? 1 : 0, d == 2 ? 1 : 0}; }

inline Vec5 load5(const ArrayView<const double>& a, std::int64_t o) {
  const std::int64_t cs = a.layout.stride_comp();
  const double* p = a.data + o;
  return {p[0], p[cs], p[2 * cs], p[3 * cs], p[4 * cs]};
}
inline void store5(const ArrayView<double>& a, std::int64_t o, const Vec5& v) {
  const std::int64_t cs = a.layout.stride_comp();
  double* p = a.data + o;
  for (int c = 0; c < 5; ++c) p[c * cs] = v[c];
}

// The faces of one cell, as plain views: direction d's face_area and gflux (face layouts).
struct CellFaceViews {
  std::array<ArrayView<const double>, 3> area, gflux;
};
CellFaceViews face_views(const FlowBlock& fb) {
  CellFaceViews v;
  for (int d = 0; d < 3; ++d) {
    v.area[d] = fb.metrics.face_area[d].view();
    v.gflux[d] = fb.gflux[d].view();
  }
  return v;
}

// The sum over the index directions that carry flux (FlowBlock::span) of the mean spectral radius of a
// cell's two faces: a local time step is CFL V / this. For the cell at offset oc of the cell layouts and,
// with T = Lanes, the cells after it along i (whose faces follow each other in every face layout).
template <class T>
inline T spectral_radius_sum_of(const CellFaceViews& v, const double* w, std::int64_t wcs, std::int64_t oc,
                                int i, int j, int k, double gamma, int dirs) {
  T wc[5];
  for (int c = 0; c < 5; ++c) wc[c] = load_lanes<T>(w + oc + c * wcs);
  const T a = sound_speed_of<T>(wc, gamma);
  T lam(0.0);
  for (int d = 0; d < dirs; ++d) {
    const auto e = unit(d);
    const ArrayLayout& fl = v.area[d].layout;
    const std::int64_t lo = fl.offset(i, j, k), hi = fl.offset(i + e[0], j + e[1], k + e[2]);
    const std::int64_t cs = fl.stride_comp();
    const auto radius = [&](std::int64_t o) {
      const double* s = v.area[d].data + o;
      return spectral_radius_of<T>(wc, a, load_lanes<T>(s), load_lanes<T>(s + cs), load_lanes<T>(s + 2 * cs),
                                   load_lanes<T>(v.gflux[d].data + o));
    };
    lam += T(0.5) * (radius(lo) + radius(hi));
  }
  return lam;
}

}  // namespace

TimeCoefficients time_coefficients(Integrator integ, bool have_previous_level, double step_ratio) {
  if (integ == Integrator::bdf2 && have_previous_level) {
    const double r = step_ratio;
    return {(1.0 + 2.0 * r) / (1.0 + r), 1.0 + r, r * r / (1.0 + r)};
  }
  return {1.0, 1.0, 0.0};
}

void compute_primitives(FlowBlock& fb, double gamma) {
  const ArrayView<const double> q = std::as_const(fb.q).view();
  const ArrayView<double> w = fb.w.view();
  exec::for_each(fb.q.layout().interior(), [=](int i, int j, int k) {
    const std::int64_t o = q.layout.offset(i, j, k);
    store5(w, o, to_primitive(load5(q, o), gamma));
  });
}

void apply_boundaries(FlowBlock& fb, const Vec5& freestream, double gamma) {
  BcContext ctx;
  ctx.w = fb.w.view();
  for (int d = 0; d < 3; ++d) {
    ctx.area[d] = std::as_const(fb.metrics.face_area[d]).view();
    ctx.gflux[d] = std::as_const(fb.gflux[d]).view();
  }
  ctx.n = fb.cells();
  ctx.freestream = freestream;
  ctx.gamma = gamma;
  // Block-to-block interfaces (periodic pairs among them) are not regions: their ghosts come from the
  // halo exchange after every block's conditions (step_phases.cpp fill_ghosts).
  const int axis = fb.span == Span::planar ? span_axis(fb) : -1;
  for (const BoundaryRegion& r : fb.boundaries) {
    if (axis >= 0 && r.kind == BcKind::symmetry && side_dir(r.side) == 2)
      apply_span_mirror(r, ctx, axis);
    else
      apply_boundary(r, ctx);
  }
}

namespace {

// The numerical fluxes of direction d's faces whose index along d lies in [lo, hi) (all of them across).
void face_fluxes_in(FlowBlock& fb, const Numerics& num, int d, int lo, int hi) {
  const auto n = fb.cells();
  const auto e = unit(d);
  IndexBox faces{{0, 0, 0}, {n[0] + e[0], n[1] + e[1], n[2] + e[2]}};
  faces.lo[d] = lo;
  faces.hi[d] = hi;
  const FaceFluxViews v{std::as_const(fb.w).view(), std::as_const(fb.metrics.face_area[d]).view(),
                        std::as_const(fb.gflux[d]).view(), fb.face_flux[d].view(), d};
  face_fluxes(v, num.scheme, num.limiter, num.flux, faces);
}

}  // namespace

void compute_face_fluxes(FlowBlock& fb, const Numerics& num, FaceBand band) {
  const auto n = fb.cells();
  for (int d = 0; d < fb.flux_directions(); ++d) {
    // Faces 2 .. n_d - 2 read cells 0 .. n_d - 1 only; the others reach into a ghost layer.
    const int lo_end = std::min(2, n[d] + 1);
    const int hi_start = std::max(lo_end, n[d] - 1);
    switch (band) {
      case FaceBand::all:
        face_fluxes_in(fb, num, d, 0, n[d] + 1);
        break;
      case FaceBand::interior:
        if (hi_start > lo_end) face_fluxes_in(fb, num, d, lo_end, hi_start);
        break;
      case FaceBand::near_ghosts:
        face_fluxes_in(fb, num, d, 0, lo_end);
        face_fluxes_in(fb, num, d, hi_start, n[d] + 1);
        break;
    }
  }
}

void compute_wall_face_fluxes(FlowBlock& fb, const Numerics& num) {
  const auto n = fb.cells();
  for (const BoundaryRegion& r : fb.boundaries) {
    const int d = side_dir(r.side);
    if (r.kind != BcKind::tangent_wall || d >= fb.flux_directions()) continue;
    IndexBox faces = r.cells;
    faces.lo[d] = side_is_high(r.side) ? n[d] : 0;
    faces.hi[d] = faces.lo[d] + 1;
    if (faces.count() == 0) continue;
    const FaceFluxViews v{std::as_const(fb.w).view(), std::as_const(fb.metrics.face_area[d]).view(),
                          std::as_const(fb.gflux[d]).view(), fb.face_flux[d].view(), d};
    face_fluxes(v, num.scheme, num.limiter, num.flux, faces);
  }
}

void compute_residual(FlowBlock& fb, const Numerics& num) {
  compute_face_fluxes(fb, num, FaceBand::all);
  sum_face_fluxes(fb);
}

void sum_face_fluxes(FlowBlock& fb) {
  const ArrayView<const int> iblank = std::as_const(fb.grid.iblank()).view();
  std::array<ArrayView<const double>, 3> ff;
  for (int d = 0; d < 3; ++d) ff[d] = std::as_const(fb.face_flux[d]).view();
  const ArrayView<double> res = fb.res.view();
  const int dirs = fb.flux_directions();
  exec::for_each(fb.res.layout().interior(), [=](int i, int j, int k) {
    const std::int64_t o = res.layout.offset(i, j, k);
    if (iblank.data[o] != grid::iblank_active) {
      store5(res, o, Vec5{});
      return;
    }
    Vec5 r{};
    for (int d = 0; d < dirs; ++d) {
      const auto e = unit(d);
      const ArrayLayout& fl = ff[d].layout;
      r = r + (load5(ff[d], fl.offset(i + e[0], j + e[1], k + e[2])) - load5(ff[d], fl.offset(i, j, k)));
    }
    store5(res, o, r);
  });
}

void compute_time_steps(FlowBlock& fb, double gamma, double cfl, double dt_global) {
  const ArrayView<double> dt = fb.dt.view();
  if (cfl <= 0.0) {
    exec::for_each(fb.dt.layout().interior(),
                   [=](int i, int j, int k) { dt.data[dt.layout.offset(i, j, k)] = dt_global; });
    return;
  }
  const CellFaceViews fv = face_views(fb);
  const ArrayView<const double> w = std::as_const(fb.w).view();
  const ArrayView<const double> vol = std::as_const(fb.metrics.volume).view();
  const int dirs = fb.flux_directions();
  const int count = fb.cells()[0];
  const std::int64_t wcs = w.layout.stride_comp();
  // A register of cells at a time along each i-line (dt, W and the volumes share one layout), the tail
  // one by one.
  constexpr int lanes = lane_count<Lanes>();
  exec::for_each_line(fb.dt.layout().interior(), [=](int j, int k) {
    const std::int64_t o0 = dt.layout.offset(0, j, k);
    int i = 0;
    for (; i + lanes <= count; i += lanes) {
      const Lanes lam = spectral_radius_sum_of<Lanes>(fv, w.data, wcs, o0 + i, i, j, k, gamma, dirs);
      store_lanes(dt.data + o0 + i, Lanes(cfl) * load_lanes<Lanes>(vol.data + o0 + i) / lam);
    }
    for (; i < count; ++i)
      dt.data[o0 + i] = cfl * vol.data[o0 + i] /
                        spectral_radius_sum_of<double>(fv, w.data, wcs, o0 + i, i, j, k, gamma, dirs);
  });
}

void compute_rhs(FlowBlock& fb, const TimeCoefficients& tc, bool unsteady) {
  const ArrayView<const int> iblank = std::as_const(fb.grid.iblank()).view();
  const ArrayView<const double> res = std::as_const(fb.res).view(), q = std::as_const(fb.q).view(),
                                qn = std::as_const(fb.q_n).view(), qnm1 = std::as_const(fb.q_nm1).view(),
                                vol = std::as_const(fb.metrics.volume).view(),
                                dt = std::as_const(fb.dt).view();
  const ArrayView<double> rhs = fb.rhs.view();
  exec::for_each(fb.rhs.layout().interior(), [=](int i, int j, int k) {
    const std::int64_t o = rhs.layout.offset(i, j, k);
    const Vec5 r = load5(res, o);
    Vec5 out{};
    if (unsteady && iblank.data[o] == grid::iblank_active) {
      const double vdt = vol.data[o] / dt.data[o];
      const Vec5 qc = load5(q, o), q1 = load5(qn, o), q2 = load5(qnm1, o);
      for (int c = 0; c < 5; ++c) out[c] = -(vdt * (tc.c0 * qc[c] - tc.c1 * q1[c] + tc.c2 * q2[c]) + r[c]);
    } else {
      out = -1.0 * r;
    }
    store5(rhs, o, out);
  });
}

namespace {

// The diagonal-block terms of the ghost cells' dependence on cell (i, j, k), which must be a boundary
// cell. A low face's flux holds A+(W_ghost) dQ_ghost and enters the residual with a minus sign, a high
// face's A-(W_ghost) dQ_ghost with a plus sign; with dQ_ghost = (dQg/dQi) dQ_i both move onto the
// diagonal. Without them the ghosts are held fixed in the solve, which on a grid one cell thick between
// two symmetry planes leaves the span faces' full |A| on the diagonal and caps the effective CFL.
Block5 ghost_diagonal_terms(const FlowBlock& fb, const CellFaceViews& fv, int i, int j, int k) {
  const auto n = fb.cells();
  const std::array<int, 3> c{i, j, k};
  Block5 out{};
  for (int s = 0; s < 6; ++s) {
    const Side side = static_cast<Side>(s);
    const int d = side_dir(side);
    const bool high = side_is_high(side);
    if (d >= fb.flux_directions() || c[d] != (high ? n[d] - 1 : 0)) continue;
    // The condition that fills this face's ghosts (none at a block-to-block interface: its ghost dQ is
    // the neighbour's, exchanged between sweeps).
    const std::optional<BcKind> kind = fb.ghost_rules.at(side, c);
    // A tangent wall's reflected ghost is held fixed: made implicit, the wall face's operator becomes
    // A+(W) + R A-(W), which has no acoustic damping of the wall pressure (in 1-D acoustics it is
    // [[0, rho a^2], [0, a]] on (p, u_n)), while the fixed ghost keeps |A| there. Measured slower on the
    // ramp (CI frames 385 -> 427 steps to 12 orders, peer deck 628 -> 721 to 4 orders). A symmetry plane is
    // made implicit: with dQ_ghost = G dQ the plane acts exactly like an interior face to the mirror image.
    if (!kind || *kind == BcKind::tangent_wall) continue;
    std::array<int, 3> f = c;
    f[d] = high ? n[d] : 0;
    const OutwardFace face = outward_face(fv.area[d], fv.gflux[d], f, high);
    Block5 dg;
    if (!ghost_jacobian(*kind, face, dg)) continue;
    const std::int64_t o = fb.jac_faces[d].offset(f[0], f[1], f[2]);
    if (high)
      out = out + to_double(fb.jac_minus[d][o]) * dg;
    else
      out = out - to_double(fb.jac_plus[d][o]) * dg;
  }
  return out;
}

// What the face-Jacobian kernel reads: W (its component stride, the cell offset along d), S and g.
struct FaceJacobianViews {
  const double* w;
  std::int64_t wcs, step;
  const double* area;
  std::int64_t acs;
  const double* g;
  double gamma;
};

// A+(W_L) into jp and A-(W_R) into jm for the face at offset `of` (its high-side cell at offset `oc`) and,
// with T = Lanes, the faces after it along i.
template <class T>
inline void face_jacobians(const FaceJacobianViews& v, std::int64_t oc, std::int64_t of, Block5f* jp,
                           Block5f* jm) {
  T wl[5], wr[5];
  for (int c = 0; c < 5; ++c) {
    wl[c] = load_lanes<T>(v.w + oc + c * v.wcs - v.step);
    wr[c] = load_lanes<T>(v.w + oc + c * v.wcs);
  }
  const T sx = load_lanes<T>(v.area + of), sy = load_lanes<T>(v.area + of + v.acs),
          sz = load_lanes<T>(v.area + of + 2 * v.acs), g = load_lanes<T>(v.g + of);
  T m[5][5];
  const auto store = [&m](Block5f* out) {
    for (int l = 0; l < lane_count<T>(); ++l)
      for (int c = 0; c < 5; ++c)
        for (int r = 0; r < 5; ++r) out[l].col[c][r] = static_cast<float>(lane_of(m[c][r], l));
  };
  sw_jacobian_of<+1, T>(wl, sx, sy, sz, g, v.gamma, m);
  store(jp);
  sw_jacobian_of<-1, T>(wr, sx, sy, sz, g, v.gamma, m);
  store(jm);
}

}  // namespace

void assemble_implicit(FlowBlock& fb, double gamma, double c0, double pseudo_cfl) {
  const auto n = fb.cells();
  fb.ghost_rules.update(fb.boundaries, n);
  const CellFaceViews fv = face_views(fb);
  const ArrayView<const double> w = std::as_const(fb.w).view();
  // Every face's blocks: A+ of its left state, A- of its right one (ghost cells at the block's faces),
  // along each i-line a register of faces at a time, the tail one by one. A planar block's span faces
  // have none (the sweep does not read them).
  const int dirs = fb.flux_directions();
  for (int d = 0; d < dirs; ++d) {
    const ArrayLayout& fl = fv.area[d].layout;
    const FaceJacobianViews v{w.data,
                              w.layout.stride_comp(),
                              d == 0 ? 1 : (d == 1 ? w.layout.stride_j() : w.layout.stride_k()),
                              fv.area[d].data,
                              fl.stride_comp(),
                              fv.gflux[d].data,
                              gamma};
    const ArrayLayout jl = fb.jac_faces[d];
    Block5f* jp = fb.jac_plus[d].data();
    Block5f* jm = fb.jac_minus[d].data();
    const int count = fl.n[0];
    constexpr int lanes = lane_count<Lanes>();
    exec::for_each_line(fl.interior(), [=](int j, int k) {
      const std::int64_t of = fl.offset(0, j, k), oc = w.layout.offset(0, j, k), ob = jl.offset(0, j, k);
      int i = 0;
      for (; i + lanes <= count; i += lanes)
        face_jacobians<Lanes>(v, oc + i, of + i, jp + ob + i, jm + ob + i);
      for (; i < count; ++i) face_jacobians<double>(v, oc + i, of + i, jp + ob + i, jm + ob + i);
    });
  }
  // The diagonal blocks c0 V/dt I + sum_d (A+(S_hi) - A-(S_lo)) [+ V/dtau I] [+ the ghosts' dependence],
  // inverted.
  const ArrayView<const double> vol = std::as_const(fb.metrics.volume).view(),
                                dt = std::as_const(fb.dt).view();
  Block5f* diag = fb.diag.data();
  const ArrayLayout dl = fb.diag_cells;
  const std::array<ArrayLayout, 3> jl = fb.jac_faces;
  std::array<const Block5f*, 3> jp{}, jm{};
  for (int d = 0; d < 3; ++d) {
    jp[d] = fb.jac_plus[d].data();
    jm[d] = fb.jac_minus[d].data();
  }
  const FlowBlock& cfb = fb;
  // Summed as its transpose, which the column-major blocks widen to contiguously.
  // The time terms of one i-line's cells, c0 V/dt [+ V/dtau], a register of cells at a time: V / dtau =
  // (sum of the spectral radii) / CFL, as compute_time_steps makes a local step.
  const std::int64_t wcs = w.layout.stride_comp();
  const auto line_time_terms = [=](int j, int k, double* out) {
    const std::int64_t o0 = w.layout.offset(0, j, k);
    constexpr int lanes = lane_count<Lanes>();
    int i = 0;
    for (; i + lanes <= n[0]; i += lanes) {
      Lanes vdt = Lanes(c0) * load_lanes<Lanes>(vol.data + o0 + i) / load_lanes<Lanes>(dt.data + o0 + i);
      if (pseudo_cfl > 0.0)
        vdt +=
            spectral_radius_sum_of<Lanes>(fv, w.data, wcs, o0 + i, i, j, k, gamma, dirs) / Lanes(pseudo_cfl);
      store_lanes(out + i, vdt);
    }
    for (; i < n[0]; ++i) {
      double vdt = c0 * vol.data[o0 + i] / dt.data[o0 + i];
      if (pseudo_cfl > 0.0)
        vdt += spectral_radius_sum_of<double>(fv, w.data, wcs, o0 + i, i, j, k, gamma, dirs) / pseudo_cfl;
      out[i] = vdt;
    }
  };
  const auto transposed_diagonal = [=, &cfb](int i, int j, int k, double vdt) {
    Block5 dgl_t = vdt * Block5::identity();
    for (int d = 0; d < dirs; ++d) {
      const auto e = unit(d);
      dgl_t = dgl_t + transpose_to_double(jp[d][jl[d].offset(i + e[0], j + e[1], k + e[2])]) -
              transpose_to_double(jm[d][jl[d].offset(i, j, k)]);
    }
    if (i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1)
      dgl_t = dgl_t + transpose(ghost_diagonal_terms(cfb, fv, i, j, k));
    return dgl_t;
  };
  // Inverted a register of cells at a time along each i-line (the inverse of the transpose is the
  // transpose of the inverse), the tail and any block that needs a row exchange one by one.
  constexpr int lanes = lane_count<Lanes>();
  exec::for_each_line(fb.q.layout().interior(), [=](int j, int k) {
    // Per thread, kept between calls (OpenMP's threads live on), grown only for a longer line.
    thread_local std::vector<double> line;
    if (line.size() < std::size_t(n[0])) line.resize(std::size_t(n[0]));
    double* vdt = line.data();
    line_time_terms(j, k, vdt);
    const std::int64_t o0 = dl.offset(0, j, k);
    int i = 0;
    for (; i + lanes <= n[0]; i += lanes) {
      Block5 blocks[lanes];
      for (int l = 0; l < lanes; ++l) blocks[l] = transposed_diagonal(i + l, j, k, vdt[i + l]);
      invert_lanes(blocks, diag + o0 + i);
    }
    for (; i < n[0]; ++i) diag[o0 + i] = from_transpose(inverse(transposed_diagonal(i, j, k, vdt[i])));
  });
}

namespace {
// The largest alpha in {1, 1/2, ..., 2^-10}, else 0, for which q + alpha dq keeps density and pressure above
// `keep` times those of q (a state that is not physical itself is left to the caller's check).
double update_fraction(const Vec5& q, const Vec5& dq, double gamma, double keep) {
  const double rho = q[0];
  const double p = (gamma - 1.0) * (q[4] - 0.5 * (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) / rho);
  if (!(rho > 0.0) || !(p > 0.0)) return 1.0;
  double alpha = 1.0;
  for (int halvings = 0; halvings <= 10; ++halvings, alpha *= 0.5) {
    const Vec5 t = q + alpha * dq;
    if (!(t[0] >= keep * rho)) continue;
    const double pt = (gamma - 1.0) * (t[4] - 0.5 * (t[1] * t[1] + t[2] * t[2] + t[3] * t[3]) / t[0]);
    if (pt >= keep * p) return alpha;
  }
  return 0.0;
}
}  // namespace

namespace {

// What one i-line of apply_update found: its first bad cell, the cells it scaled.
struct LineUpdate {
  BadCell bad;
  long limited = 0;
};

// Per-line results of a kernel, kept between calls so that a step allocates only when a block is larger
// than any before (called from outside parallel regions).
template <class T>
std::vector<T>& line_scratch(std::size_t lines) {
  thread_local std::vector<T> v;
  if (v.size() < lines) v.resize(lines);
  return v;
}

}  // namespace

BadCell apply_update(FlowBlock& fb, double gamma, double update_limit, long* limited) {
  const auto n = fb.cells();
  const double keep = 1.0 - update_limit;
  const ArrayView<const int> iblank = std::as_const(fb.grid.iblank()).view();
  const ArrayView<double> qv = fb.q.view();
  const ArrayView<const double> dqv = std::as_const(fb.dq).view();
  const std::size_t lines = std::size_t(n[1]) * std::size_t(n[2]);
  LineUpdate* out = line_scratch<LineUpdate>(lines).data();
  // Lines in parallel, each cell by the same operations; the first bad cell in lexicographic order is
  // then the first line's that has one.
  exec::for_each_line(qv.layout.interior(), [=](int j, int k) {
    LineUpdate lu;
    for (int i = 0; i < n[0]; ++i) {
      const std::int64_t o = qv.layout.offset(i, j, k);
      if (iblank.data[o] != grid::iblank_active) continue;
      const Vec5 q0 = load5(ArrayView<const double>{qv.data, qv.layout}, o);
      Vec5 dq = load5(dqv, o);
      if (update_limit > 0.0) {
        const double alpha = update_fraction(q0, dq, gamma, keep);
        if (alpha < 1.0) {
          dq = alpha * dq;
          ++lu.limited;
        }
      }
      const Vec5 q = q0 + dq;
      store5(qv, o, q);
      if (lu.bad.found) continue;
      for (int c = 0; c < 5; ++c)
        if (!std::isfinite(q[c])) {
          lu.bad = {true, {i, j, k}, c, q[c]};
          break;
        }
      if (lu.bad.found) continue;
      if (q[0] <= 0.0) {
        lu.bad = {true, {i, j, k}, 0, q[0]};
        continue;
      }
      const double p = to_primitive(q, gamma)[p_p];
      if (!(p > 0.0)) lu.bad = {true, {i, j, k}, 5, p};
    }
    out[std::size_t(j) + std::size_t(n[1]) * std::size_t(k)] = lu;
  });
  BadCell bad;
  for (std::size_t l = 0; l < lines; ++l) {
    if (limited) *limited += out[l].limited;
    if (!bad.found && out[l].bad.found) bad = out[l].bad;
  }
  return bad;
}

ResidualSums residual_sums(const FlowBlock& fb) {
  const auto n = fb.cells();
  const ArrayView<const int> iblank = fb.grid.iblank().view();
  const ArrayView<const double> res = fb.res.view(), vol = fb.metrics.volume.view();
  const std::size_t lines = std::size_t(n[1]) * std::size_t(n[2]);
  ResidualSums* part = line_scratch<ResidualSums>(lines).data();
  // Per i-line sums in parallel, then the lines added in a fixed order: the same on any thread count.
  exec::for_each_line(res.layout.interior(), [=](int j, int k) {
    ResidualSums s;
    for (int i = 0; i < n[0]; ++i) {
      const std::int64_t o = res.layout.offset(i, j, k);
      if (iblank.data[o] != grid::iblank_active) continue;
      const double inv = 1.0 / vol.data[o];
      const Vec5 r = load5(res, o);
      for (int c = 0; c < 5; ++c) s.sum_sq[c] += (r[c] * inv) * (r[c] * inv);
      ++s.cells;
    }
    part[std::size_t(j) + std::size_t(n[1]) * std::size_t(k)] = s;
  });
  ResidualSums out;
  for (std::size_t l = 0; l < lines; ++l) {
    for (int c = 0; c < 5; ++c) out.sum_sq[c] += part[l].sum_sq[c];
    out.cells += part[l].cells;
  }
  return out;
}

}  // namespace freeflight::flow
