#include "flow/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/for_each.hpp"
#include "flow/gas.hpp"

namespace freeflight::flow {

std::string_view to_string(BcKind k) { return name_of(k); }

std::string_view to_string(Side s) { return name_of(s); }

Vec5 farfield_state(const Vec5& wi, const Vec5& winf, const Vec3& n, double at, double gamma) {
  const double gm1 = gamma - 1.0;
  const double ai = sound_speed(wi, gamma), ainf = sound_speed(winf, gamma);
  const double ui = velocity_of(wi).x * n.x + velocity_of(wi).y * n.y + velocity_of(wi).z * n.z - at;
  const double uinf = dot(velocity_of(winf), n) - at;
  if (std::abs(ui) >= ai) return ui < 0.0 ? winf : wi;  // supersonic relative to the grid: all waves one way
  const double rplus = ui + 2.0 * ai / gm1;             // leaves the domain: from the interior
  const double rminus = uinf - 2.0 * ainf / gm1;        // enters: from the free stream
  const double ub = 0.5 * (rplus + rminus);
  const double ab = 0.25 * gm1 * (rplus - rminus);
  // Inflow takes entropy and tangential velocity from the free stream, outflow from the interior.
  const Vec5& src = ub < 0.0 ? winf : wi;
  const double usrc = ub < 0.0 ? uinf : ui;
  const double entropy = src[p_p] / std::pow(src[p_rho], gamma);
  const double rho = std::pow(ab * ab / (gamma * entropy), 1.0 / gm1);
  const Vec3 v = velocity_of(src) + (ub - usrc) * n;
  return {rho, v.x, v.y, v.z, rho * ab * ab / gamma};
}

OutwardFace outward_face(const ArrayView<const double>& area, const ArrayView<const double>& gflux,
                         const std::array<int, 3>& f, bool high) {
  Vec3 sv{area(f[0], f[1], f[2], 0), area(f[0], f[1], f[2], 1), area(f[0], f[1], f[2], 2)};
  double g = gflux(f[0], f[1], f[2]);
  if (!high) {
    sv = -sv;
    g = -g;
  }
  const double a = norm(sv);
  return {sv / a, g / a};
}

bool ghost_jacobian(BcKind kind, const OutwardFace& face, Block5& dqg_dqi) {
  switch (kind) {
    case BcKind::tangent_wall:
    case BcKind::symmetry: {
      // u_g = u - 2 (u . n - a_t) n with rho, p kept: (rho u)_g = R (rho u) + 2 a_t rho n with
      // R = I - 2 n n^T, and |u_g|^2 = |u|^2 - 4 a_t (u . n - a_t), so E_g = E - 2 a_t (rho u) . n + 2 a_t^2
      // rho.
      const double nv[3] = {face.n.x, face.n.y, face.n.z};
      const double at = face.at;
      dqg_dqi = Block5{};
      dqg_dqi(0, 0) = 1.0;
      for (int r = 0; r < 3; ++r) {
        dqg_dqi(1 + r, 0) = 2.0 * at * nv[r];
        for (int c = 0; c < 3; ++c) dqg_dqi(1 + r, 1 + c) = (r == c ? 1.0 : 0.0) - 2.0 * nv[r] * nv[c];
        dqg_dqi(4, 1 + r) = -2.0 * at * nv[r];
      }
      dqg_dqi(4, 0) = 2.0 * at * at;
      dqg_dqi(4, 4) = 1.0;
      return true;
    }
    case BcKind::extrapolation:
      dqg_dqi = Block5::identity();
      return true;
    case BcKind::farfield:
    case BcKind::supersonic_inflow:
    case BcKind::periodic:
    case BcKind::polar_axis:  // the collapsed face has no area: its Jacobians vanish
    case BcKind::overset:     // its cells are receivers: not in the implicit operator
      return false;
  }
  return false;
}

namespace {

Vec5 get5(const ArrayView<double>& w, int i, int j, int k) {
  return {w(i, j, k, 0), w(i, j, k, 1), w(i, j, k, 2), w(i, j, k, 3), w(i, j, k, 4)};
}
void put5(const ArrayView<double>& w, int i, int j, int k, const Vec5& v) {
  for (int c = 0; c < 5; ++c) w(i, j, k, c) = v[c];
}

}  // namespace

void apply_boundary(const BoundaryRegion& region, const BcContext& ctx) {
  if (region.kind == BcKind::periodic)
    throw std::logic_error(
        "apply_boundary: a periodic region reached the flow solver; periodic pairs are block-to-block "
        "interfaces of a block with itself (grid::BlockInterface with a translation)");
  const int d = side_dir(region.side);
  const bool high = side_is_high(region.side);
  const int nd = ctx.n[d];
  IndexBox face = region.cells;
  face.lo[d] = high ? nd - 1 : 0;  // the boundary cells
  face.hi[d] = face.lo[d] + 1;
  const int out = high ? 1 : -1;  // index step out of the domain
  const ArrayView<double>& w = ctx.w;

  // The ghost layer `layer` (1, 2) of boundary cell c, and the interior cell it mirrors. A block one cell
  // thick has no second cell to mirror, so both layers mirror the one cell (reading past it would read the
  // opposite face's ghost, whatever the last fill left there: the run would depend on its history, and a
  // restart or an output would change it).
  const auto ghost = [&](std::array<int, 3> c, int layer) {
    c[d] += out * layer;
    return c;
  };
  const auto mirror = [&](std::array<int, 3> c, int layer) {
    c[d] = std::clamp(c[d] - out * (layer - 1), 0, nd - 1);
    return c;
  };
  const auto put_both_layers = [&](const std::array<int, 3>& c, const Vec5& v) {
    for (int layer = 1; layer <= 2; ++layer) {
      const std::array<int, 3> gh = ghost(c, layer);
      put5(w, gh[0], gh[1], gh[2], v);
    }
  };
  const auto normal_at = [&](std::array<int, 3> c) {
    c[d] = high ? nd : 0;  // the boundary face (index n_d on the high side, 0 on the low side)
    return outward_face(ctx.area[d], ctx.gflux[d], c, high);
  };

  // Kernels over the region's boundary cells (core/for_each.hpp), one per kind so that no face pays for
  // another kind's work (a copy needs no normal, the far field's state serves both layers): each writes
  // only its own two ghosts and reads interior cells, so the faces run in parallel; on a grid one cell
  // thick these faces are as many as the cells. Regions stay in order (a later one overrides an earlier
  // one on a shared edge).
  switch (region.kind) {
    case BcKind::tangent_wall:
    case BcKind::symmetry:
      exec::for_each(face, [&](int i, int j, int k) {
        const std::array<int, 3> c{i, j, k};
        const OutwardFace of = normal_at(c);
        const Vec3 nrm = of.n;
        for (int layer = 1; layer <= 2; ++layer) {
          const std::array<int, 3> src = mirror(c, layer), gh = ghost(c, layer);
          Vec5 v = get5(w, src[0], src[1], src[2]);
          const double un = v[p_u] * nrm.x + v[p_v] * nrm.y + v[p_w] * nrm.z - of.at;
          v[p_u] -= 2.0 * un * nrm.x;
          v[p_v] -= 2.0 * un * nrm.y;
          v[p_w] -= 2.0 * un * nrm.z;
          put5(w, gh[0], gh[1], gh[2], v);
        }
      });
      break;
    case BcKind::farfield:
      exec::for_each(face, [&](int i, int j, int k) {
        const std::array<int, 3> c{i, j, k};
        const OutwardFace of = normal_at(c);
        put_both_layers(c, farfield_state(get5(w, i, j, k), ctx.freestream, of.n, of.at, ctx.gamma));
      });
      break;
    case BcKind::supersonic_inflow:
      exec::for_each(face, [&](int i, int j, int k) { put_both_layers({i, j, k}, ctx.freestream); });
      break;
    case BcKind::extrapolation:
    case BcKind::overset:
      exec::for_each(face, [&](int i, int j, int k) { put_both_layers({i, j, k}, get5(w, i, j, k)); });
      break;
    case BcKind::polar_axis:
      // No flux crosses a face of zero area; the ghosts only feed the reconstruction of the next face,
      // and the mirror image makes it first order there (zero slope in the axis cell).
      exec::for_each(face, [&](int i, int j, int k) {
        for (int layer = 1; layer <= 2; ++layer) {
          const std::array<int, 3> src = mirror({i, j, k}, layer), gh = ghost({i, j, k}, layer);
          put5(w, gh[0], gh[1], gh[2], get5(w, src[0], src[1], src[2]));
        }
      });
      break;
    case BcKind::periodic:  // refused above
      break;
  }
}

void apply_span_mirror(const BoundaryRegion& region, const BcContext& ctx, int axis) {
  if (region.kind != BcKind::symmetry || side_dir(region.side) != 2 || ctx.n[2] != 1 || axis < 0 || axis > 2)
    throw std::logic_error(
        "apply_span_mirror: not a symmetry region on the span side of a block one cell thick");
  const int out = side_is_high(region.side) ? 1 : -1;
  IndexBox face = region.cells;
  face.lo[2] = 0;
  face.hi[2] = 1;
  const ArrayView<double>& w = ctx.w;
  exec::for_each(face, [&](int i, int j, int) {
    Vec5 v = get5(w, i, j, 0);
    v[p_u + axis] = -v[p_u + axis];
    put5(w, i, j, out, v);
    put5(w, i, j, 2 * out, v);
  });
}

}  // namespace freeflight::flow
