// Unit tests of the pure flux kernels: consistency, upwinding, Jacobians, frame invariance, MUSCL.
#include <gtest/gtest.h>

#include <algorithm>

#include "flow/block5f.hpp"
#include "flow/face_flux.hpp"
#include "flow/gas.hpp"
#include "flow/muscl.hpp"
#include "flow/roe.hpp"
#include "flow/steger_warming.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;
// Round-off of a handful of O(1) operations on O(1) values; 1e-13 leaves a factor ~500 over 2e-16.
constexpr double tight = 1e-13;

const Face oblique_face{{0.3, -0.7, 0.45}, 0.0};

void expect_near(const Vec5& a, const Vec5& b, double tol) {
  for (int c = 0; c < 5; ++c) EXPECT_NEAR(a[c], b[c], tol * (1.0 + std::abs(b[c]))) << "component " << c;
}

TEST(Gas, PrimitiveConservedRoundTrip) {
  const Vec5 w{1.3, 0.4, -0.2, 0.7, 0.9};
  expect_near(to_primitive(to_conserved(w, gam), gam), w, tight);
  EXPECT_NEAR(sound_speed(freestream_primitive(0.8, 0.1, 0.2, gam), gam), 1.0, tight);
}

TEST(Flux, RoeAndStegerWarmingAreConsistent) {
  const Vec5 w{1.1, 0.5, 0.2, -0.3, 0.8};
  Face f = oblique_face;
  f.g = 0.17;
  const FluxParams prm{gam, 0.1};
  expect_near(roe_flux(w, w, f, prm), ale_flux(w, f, gam), tight);
  expect_near(steger_warming_flux(w, w, f, prm), ale_flux(w, f, gam), tight);
}

TEST(Flux, RoeIsExactUpwindForSupersonicRelativeFlow) {
  // Both states move at Mach > 1 relative to the grid along S: all Roe eigenvalues are positive (and
  // above the entropy-fix threshold), so the Roe property makes the flux the left state's flux.
  Face f{{1.0, 0.2, 0.0}, 0.0};
  f.g = dot(Vec3{-0.5, 0.0, 0.0}, f.S);  // grid moves upstream: relative Mach about 2.5
  const Vec5 wl{1.0, 2.0, 0.1, 0.0, 1.0 / gam};
  const Vec5 wr{1.2, 1.9, 0.0, 0.1, 0.9 / gam};
  expect_near(roe_flux(wl, wr, f, {gam, 0.1}), ale_flux(wl, f, gam), tight);
  expect_near(steger_warming_flux(wl, wr, f, {gam, 0.1}), ale_flux(wl, f, gam), tight);
}

TEST(Flux, RoeResolvesAStationaryContact) {
  // A contact at rest relative to the moving grid (same p, same relative velocity zero normal) gives
  // zero mass flux: the entropy wave is not smeared by Roe (its eigenvalue U~ is zero up to the fix).
  Face f{{0.0, 1.0, 0.0}, 0.3};
  const Vec5 wl{1.0, 0.2, 0.3, 0.0, 0.7};
  const Vec5 wr{2.0, 0.2, 0.3, 0.0, 0.7};
  const Vec5 fl = roe_flux(wl, wr, f, {gam, 0.0});
  EXPECT_NEAR(fl[0], 0.0, tight);
  EXPECT_NEAR(fl[2], 0.7 * 1.0 + 0.0, tight);  // momentum: only pressure p S_y (rho v U = 0)
}

// Central finite difference of the ALE flux with respect to Q.
Block5 fd_jacobian(const Vec5& w, const Face& f) {
  const Vec5 q = to_conserved(w, gam);
  Block5 j;
  for (int c = 0; c < 5; ++c) {
    const double h = 1e-6 * (1.0 + std::abs(q[c]));
    Vec5 qp = q, qm = q;
    qp[c] += h;
    qm[c] -= h;
    const Vec5 fp = ale_flux(to_primitive(qp, gam), f, gam), fm = ale_flux(to_primitive(qm, gam), f, gam);
    for (int r = 0; r < 5; ++r) j.a[r][c] = (fp[r] - fm[r]) / (2 * h);
  }
  return j;
}

// Central differences with h = 1e-6 have truncation error O(h^2) ~ 1e-12 and round-off ~ eps/h ~ 1e-10.
constexpr double fd_tol = 1e-8;

TEST(Jacobian, SplitJacobiansSumToTheExactAleJacobian) {
  Face f = oblique_face;
  f.g = -0.2;
  const Vec5 w{1.1, 0.3, 0.2, -0.4, 0.75};
  const Block5 sum = sw_jacobian(w, f, gam, +1) + sw_jacobian(w, f, gam, -1);
  const Block5 fd = fd_jacobian(w, f);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(sum(r, c), fd(r, c), fd_tol) << r << "," << c;
}

TEST(Jacobian, PlusJacobianIsExactForSupersonicFlowAndMinusVanishes) {
  Face f{{0.8, 0.1, -0.1}, 0.0};
  f.g = dot(Vec3{-0.3, 0.1, 0.0}, f.S);
  const Vec5 w{0.9, 1.8, 0.2, 0.1, 0.7};
  const Block5 ap = sw_jacobian(w, f, gam, +1), am = sw_jacobian(w, f, gam, -1);
  const Block5 fd = fd_jacobian(w, f);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) {
      EXPECT_NEAR(ap(r, c), fd(r, c), fd_tol);
      EXPECT_NEAR(am(r, c), 0.0, tight);
    }
}

TEST(Jacobian, JacobianTimesStateIsTheSplitFluxOfTheResidual) {
  // STYLE.md: residual and Jacobian from one place. A+- Q must be the F+- that the residual uses.
  Face f = oblique_face;
  f.g = 0.1;
  const Vec5 w{1.05, 0.2, -0.1, 0.3, 0.69};
  const Vec5 q = to_conserved(w, gam);
  for (int s : {+1, -1}) expect_near(sw_jacobian(w, f, gam, s) * q, sw_split_flux(w, f, gam, s), tight);
}

// The stored operator: column-major float blocks, whose product is the double block's rounded.
TEST(Jacobian, SinglePrecisionBlocksAreTheDoubleOnesRounded) {
  const Vec5 w{1.05, 0.2, -0.1, 0.3, 0.69};
  Face f = oblique_face;
  f.g = 0.13;
  const Vec5 x{0.7, -1.1, 0.4, 2.3, -0.6};
  for (int s : {+1, -1}) {
    const Block5 m = sw_jacobian(w, f, gam, s);
    const Block5f single = to_single(m);
    const Block5 back = to_double(single), back_t = transpose_to_double(single);
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 5; ++c) {
        EXPECT_EQ(single.col[c][r], static_cast<float>(m(r, c)));
        EXPECT_EQ(back(r, c), static_cast<double>(single.col[c][r]));
        EXPECT_EQ(back_t(c, r), back(r, c));
      }
    expect_near(mul(single, x), back * x, tight);
    const Block5f round_trip = from_transpose(transpose(back));
    for (int c = 0; c < 5; ++c)
      for (int r = 0; r < 5; ++r) EXPECT_EQ(round_trip.col[c][r], single.col[c][r]);
  }
}

TEST(Flux, SchemesAreGalileanInvariant) {
  // A flux with grid speed x_t and inertial velocities V equals the flux of the relative states V - x_t
  // on a static grid, shifted back: momentum + x_t mass, energy + x_t . momentum + |x_t|^2/2 mass (which
  // is the p a_t term and the momentum terms of DESIGN.md's flux).
  const Vec3 xt{0.6, -0.25, 0.4};
  const Face moving{oblique_face.S, dot(xt, oblique_face.S)};
  const Face fixed{oblique_face.S, 0.0};
  const Vec5 wl{1.0, 0.9, 0.1, 0.2, 0.71};
  const Vec5 wr{1.3, 0.6, -0.2, 0.35, 0.95};
  auto rel = [&](Vec5 w) {
    w[p_u] -= xt.x;
    w[p_v] -= xt.y;
    w[p_w] -= xt.z;
    return w;
  };
  const FluxParams prm{gam, 0.1};
  expect_near(ale_flux(wl, moving, gam), galilean_shift(ale_flux(rel(wl), fixed, gam), xt), tight);
  expect_near(roe_flux(wl, wr, moving, prm), galilean_shift(roe_flux(rel(wl), rel(wr), fixed, prm), xt),
              tight);
  expect_near(steger_warming_flux(wl, wr, moving, prm),
              galilean_shift(steger_warming_flux(rel(wl), rel(wr), fixed, prm), xt), tight);
}

TEST(Flux, HartenFixIsContinuous) {
  const double d = 0.1;
  EXPECT_NEAR(harten_abs(d * (1 - 1e-12), d), d, 1e-12);
  EXPECT_DOUBLE_EQ(harten_abs(-0.5, d), 0.5);
  EXPECT_DOUBLE_EQ(harten_abs(0.0, d), 0.05);
}

TEST(Muscl, LinearDataIsReconstructedExactly) {
  const Vec5 m{1.0, 0.1, 0.2, 0.3, 0.7}, c{1.1, 0.2, 0.25, 0.2, 0.8}, p{1.2, 0.3, 0.3, 0.1, 0.9};
  for (Limiter lim : {Limiter::van_albada, Limiter::minmod}) {
    const Vec5 r = reconstruct(m, c, p, lim);
    const Vec5 l = reconstruct(p, c, m, lim);
    for (int q = 0; q < 5; ++q) {
      // van Albada's epsilon perturbs the slope by ~eps / slope^2 ~ 1e-10 for slopes of 0.1.
      EXPECT_NEAR(r[q], 0.5 * (c[q] + p[q]), 1e-9);
      EXPECT_NEAR(l[q], 0.5 * (c[q] + m[q]), 1e-9);
    }
  }
  EXPECT_EQ(reconstruct(m, c, p, Limiter::first_order), c);
}

TEST(Muscl, ExtremaAndUniformDataFallBackToTheCellValue) {
  const Vec5 m{1.0, 0.1, 0.2, 0.3, 0.7}, c{1.5, 0.3, 0.25, 0.2, 0.8};
  EXPECT_EQ(reconstruct(m, c, m, Limiter::van_albada), c);  // an extremum in every component
  EXPECT_EQ(reconstruct(c, c, c, Limiter::van_albada), c);  // uniform: bit-exact, needed for free stream
  // Minmod takes the smaller slope: dm = 0.5, dp = 0.1 -> face = c + 0.05.
  const Vec5 p{1.6, 0.4, 0.3, 0.1, 0.9};
  EXPECT_NEAR(reconstruct(m, c, p, Limiter::minmod)[0], 1.55, tight);
}

}  // namespace
}  // namespace freeflight::flow
