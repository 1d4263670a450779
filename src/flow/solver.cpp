#include "flow/solver.hpp"

#include <algorithm>
#include <cmath>

#include "flow/gas.hpp"
#include "flow/muscl.hpp"
#include "flow/roe.hpp"
#include "flow/steger_warming.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::flow {

namespace {

constexpr std::array<int, 3> unit(int d) { return {d == 0 ? 1 : 0, d == 1 ? 1 : 0, d == 2 ? 1 : 0}; }

inline Vec3 get3(const GhostedArray<double>& a, int i, int j, int k) {
  return {a(i, j, k, 0), a(i, j, k, 1), a(i, j, k, 2)};
}

inline bool physical(const Vec5& w) { return w[p_rho] > 0.0 && w[p_p] > 0.0; }

// One numerical flux by the chosen scheme (the switch is on a loop-invariant value: predictable).
inline Vec5 numerical_flux(const Vec5& wl, const Vec5& wr, const Face& f, const Numerics& num) {
  switch (num.scheme) {
    case Scheme::roe:
      return roe_flux(wl, wr, f, num.flux);
    case Scheme::steger_warming:
      return steger_warming_flux(wl, wr, f, num.flux);
  }
  return {};
}

inline bool active(const FlowBlock& fb, int i, int j, int k) {
  return fb.grid.iblank()(i, j, k) == grid::iblank_active;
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
  const auto n = fb.cells();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) put5(fb.w, i, j, k, to_primitive(get5(fb.q, i, j, k), gamma));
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
  for (const BoundaryRegion& r : fb.boundaries) apply_boundary(r, ctx);
}

namespace {

// The numerical fluxes of direction d's faces whose index along d lies in [lo, hi) (all of them across).
void face_fluxes(FlowBlock& fb, const Numerics& num, int d, int lo, int hi) {
  const auto n = fb.cells();
  const auto e = unit(d);
  GhostedArray<double>& ff = fb.face_flux[d];
  const auto& s = fb.metrics.face_area[d];
  const auto& g = fb.gflux[d];
  std::array<int, 3> from{0, 0, 0}, to{n[0] + e[0], n[1] + e[1], n[2] + e[2]};
  from[d] = lo;
  to[d] = hi;
#pragma omp parallel for schedule(static)
  for (int k = from[2]; k < to[2]; ++k)
    for (int j = from[1]; j < to[1]; ++j)
      for (int i = from[0]; i < to[0]; ++i) {
        const Vec5 wll = get5(fb.w, i - 2 * e[0], j - 2 * e[1], k - 2 * e[2]);
        const Vec5 wl = get5(fb.w, i - e[0], j - e[1], k - e[2]);
        const Vec5 wr = get5(fb.w, i, j, k);
        const Vec5 wrr = get5(fb.w, i + e[0], j + e[1], k + e[2]);
        Vec5 left = reconstruct(wll, wl, wr, num.limiter);
        Vec5 right = reconstruct(wrr, wr, wl, num.limiter);
        if (!physical(left) || !physical(right)) {  // first order where MUSCL would leave physics
          left = wl;
          right = wr;
        }
        const Face f{get3(s, i, j, k), g(i, j, k)};
        put5(ff, i, j, k, numerical_flux(left, right, f, num));
      }
}

}  // namespace

void compute_face_fluxes(FlowBlock& fb, const Numerics& num, FaceBand band) {
  const auto n = fb.cells();
  for (int d = 0; d < 3; ++d) {
    // Faces 2 .. n_d - 2 read cells 0 .. n_d - 1 only; the others reach into a ghost layer.
    const int lo_end = std::min(2, n[d] + 1);
    const int hi_start = std::max(lo_end, n[d] - 1);
    switch (band) {
      case FaceBand::all:
        face_fluxes(fb, num, d, 0, n[d] + 1);
        break;
      case FaceBand::interior:
        if (hi_start > lo_end) face_fluxes(fb, num, d, lo_end, hi_start);
        break;
      case FaceBand::near_ghosts:
        face_fluxes(fb, num, d, 0, lo_end);
        face_fluxes(fb, num, d, hi_start, n[d] + 1);
        break;
    }
  }
}

void compute_residual(FlowBlock& fb, const Numerics& num) {
  compute_face_fluxes(fb, num, FaceBand::all);
  sum_face_fluxes(fb);
}

void sum_face_fluxes(FlowBlock& fb) {
  const auto n = fb.cells();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (!active(fb, i, j, k)) {
          put5(fb.res, i, j, k, Vec5{});
          continue;
        }
        Vec5 r{};
        for (int d = 0; d < 3; ++d) {
          const auto e = unit(d);
          const GhostedArray<double>& ff = fb.face_flux[d];
          r = r + (get5(ff, i + e[0], j + e[1], k + e[2]) - get5(ff, i, j, k));
        }
        put5(fb.res, i, j, k, r);
      }
}

namespace {
// The sum over the three index directions of the mean spectral radius of a cell's two faces: a local time
// step is CFL V / this.
double spectral_radius_sum(const FlowBlock& fb, int i, int j, int k, double gamma) {
  const Vec5 w = get5(fb.w, i, j, k);
  double lam = 0.0;
  for (int d = 0; d < 3; ++d) {
    const auto e = unit(d);
    const auto& s = fb.metrics.face_area[d];
    const auto& g = fb.gflux[d];
    const Face lo{get3(s, i, j, k), g(i, j, k)};
    const Face hi{get3(s, i + e[0], j + e[1], k + e[2]), g(i + e[0], j + e[1], k + e[2])};
    lam += 0.5 * (spectral_radius(w, lo, gamma) + spectral_radius(w, hi, gamma));
  }
  return lam;
}
}  // namespace

void compute_time_steps(FlowBlock& fb, double gamma, double cfl, double dt_global) {
  const auto n = fb.cells();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (cfl <= 0.0) {
          fb.dt(i, j, k) = dt_global;
          continue;
        }
        fb.dt(i, j, k) = cfl * fb.metrics.volume(i, j, k) / spectral_radius_sum(fb, i, j, k, gamma);
      }
}

void compute_rhs(FlowBlock& fb, const TimeCoefficients& tc, bool unsteady) {
  const auto n = fb.cells();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Vec5 r = get5(fb.res, i, j, k);
        Vec5 out{};
        if (unsteady && active(fb, i, j, k)) {
          const double vdt = fb.metrics.volume(i, j, k) / fb.dt(i, j, k);
          for (int c = 0; c < 5; ++c)
            out[c] = -(
                vdt * (tc.c0 * fb.q(i, j, k, c) - tc.c1 * fb.q_n(i, j, k, c) + tc.c2 * fb.q_nm1(i, j, k, c)) +
                r[c]);
        } else {
          out = -1.0 * r;
        }
        put5(fb.rhs, i, j, k, out);
      }
}

namespace {

// The diagonal-block terms of the ghost cells' dependence on cell (i, j, k), which must be a boundary
// cell. A low face's flux holds A+(W_ghost) dQ_ghost and enters the residual with a minus sign, a high
// face's A-(W_ghost) dQ_ghost with a plus sign; with dQ_ghost = (dQg/dQi) dQ_i both move onto the
// diagonal. Without them the ghosts are held fixed in the solve, which on a grid one cell thick between
// two symmetry planes leaves the span faces' full |A| on the diagonal and caps the effective CFL.
Block5 ghost_diagonal_terms(const FlowBlock& fb, int i, int j, int k) {
  const auto n = fb.cells();
  const std::array<int, 3> c{i, j, k};
  Block5 out{};
  for (int s = 0; s < 6; ++s) {
    const Side side = static_cast<Side>(s);
    const int d = side_dir(side);
    const bool high = side_is_high(side);
    if (c[d] != (high ? n[d] - 1 : 0)) continue;
    // The condition that fills this face's ghosts: the last region covering it. A face of a
    // block-to-block interface has none: its ghost dQ is the neighbour's, exchanged between sweeps.
    const BoundaryRegion* bc = nullptr;
    for (const BoundaryRegion& r : fb.boundaries) {
      if (r.side != side) continue;
      std::array<int, 3> p = c;
      p[d] = r.cells.lo[d];  // the range along the side's own direction is ignored
      if (r.cells.contains(p[0], p[1], p[2])) bc = &r;
    }
    if (bc == nullptr) continue;
    // A tangent wall's reflected ghost is held fixed: made implicit, the wall face's operator becomes
    // A+(W) + R A-(W), which has no acoustic damping of the wall pressure (in 1-D acoustics it is
    // [[0, rho a^2], [0, a]] on (p, u_n)), while the fixed ghost keeps |A| there. Measured slower on the
    // ramp (CI frames 385 -> 427 steps to 12 orders, peer deck 628 -> 721 to 4 orders). A symmetry plane is
    // made implicit: with dQ_ghost = G dQ the plane acts exactly like an interior face to the mirror image.
    if (bc->kind == BcKind::tangent_wall) continue;
    std::array<int, 3> f = c;
    f[d] = high ? n[d] : 0;
    const OutwardFace face = outward_face(std::as_const(fb.metrics.face_area[d]).view(),
                                          std::as_const(fb.gflux[d]).view(), f, high);
    Block5 dg;
    if (!ghost_jacobian(bc->kind, face, dg)) continue;
    const std::int64_t o = fb.face_flux[d].layout().offset(f[0], f[1], f[2]);
    if (high)
      out = out + to_double(fb.jac_minus[d][o]) * dg;
    else
      out = out - to_double(fb.jac_plus[d][o]) * dg;
  }
  return out;
}

}  // namespace

void assemble_implicit(FlowBlock& fb, double gamma, double c0, double pseudo_cfl) {
  const auto n = fb.cells();
  for (int d = 0; d < 3; ++d) {
    const auto e = unit(d);
    const ArrayLayout& fl = fb.face_flux[d].layout();
    const auto& s = fb.metrics.face_area[d];
    const auto& g = fb.gflux[d];
    const int nk = n[2] + e[2], nj = n[1] + e[1], ni = n[0] + e[0];
#pragma omp parallel for schedule(static)
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i) {
          const Face f{get3(s, i, j, k), g(i, j, k)};
          const std::int64_t o = fl.offset(i, j, k);
          fb.jac_plus[d][o] = to_single(sw_jacobian(get5(fb.w, i - e[0], j - e[1], k - e[2]), f, gamma, +1));
          fb.jac_minus[d][o] = to_single(sw_jacobian(get5(fb.w, i, j, k), f, gamma, -1));
        }
  }
  const ArrayLayout& cl = fb.q.layout();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        double vdt = c0 * fb.metrics.volume(i, j, k) / fb.dt(i, j, k);
        if (pseudo_cfl > 0.0) {
          // V / dtau = (sum of the spectral radii) / CFL, as compute_time_steps makes a local step.
          vdt += spectral_radius_sum(fb, i, j, k, gamma) / pseudo_cfl;
        }
        Block5 dgl = vdt * Block5::identity();
        for (int d = 0; d < 3; ++d) {
          const auto e = unit(d);
          const ArrayLayout& fl = fb.face_flux[d].layout();
          dgl = dgl + to_double(fb.jac_plus[d][fl.offset(i + e[0], j + e[1], k + e[2])]) -
                to_double(fb.jac_minus[d][fl.offset(i, j, k)]);
        }
        if (i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1)
          dgl = dgl + ghost_diagonal_terms(fb, i, j, k);
        fb.diag[cl.offset(i, j, k)] = to_single(inverse(dgl));
      }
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

BadCell apply_update(FlowBlock& fb, double gamma, double update_limit, long* limited) {
  const auto n = fb.cells();
  const double keep = 1.0 - update_limit;
  BadCell bad;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (!active(fb, i, j, k)) continue;
        const Vec5 q0 = get5(fb.q, i, j, k);
        Vec5 dq = get5(fb.dq, i, j, k);
        if (update_limit > 0.0) {
          const double alpha = update_fraction(q0, dq, gamma, keep);
          if (alpha < 1.0) {
            dq = alpha * dq;
            if (limited) ++*limited;
          }
        }
        Vec5 q = q0 + dq;
        put5(fb.q, i, j, k, q);
        if (bad.found) continue;
        for (int c = 0; c < 5; ++c)
          if (!std::isfinite(q[c])) {
            bad = {true, {i, j, k}, c, q[c]};
            break;
          }
        if (bad.found) continue;
        if (q[0] <= 0.0) {
          bad = {true, {i, j, k}, 0, q[0]};
          continue;
        }
        const double p = to_primitive(q, gamma)[p_p];
        if (!(p > 0.0)) bad = {true, {i, j, k}, 5, p};
      }
  return bad;
}

ResidualSums residual_sums(const FlowBlock& fb) {
  const auto n = fb.cells();
  ResidualSums out;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (!active(fb, i, j, k)) continue;
        const double inv = 1.0 / fb.metrics.volume(i, j, k);
        for (int c = 0; c < 5; ++c) {
          const double r = fb.res(i, j, k, c) * inv;
          out.sum_sq[c] += r * r;
        }
        ++out.cells;
      }
  return out;
}

}  // namespace freeflight::flow
