#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/angle_unwrap.hpp"
#include "core/constants.hpp"
#include "core/euler.hpp"
#include "core/quat.hpp"
#include "core/rigid_transform.hpp"

using namespace freeflight;

namespace {
// Rotation compositions here take a few dozen flops; 1e-13 is ~500 ulps of 1, generous for round-off
// and far below any real error (a wrong sign or axis gives O(1)).
constexpr double tol = 1e-13;

double max_abs_diff(const Mat3& a, const Mat3& b) {
  double m = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m = std::max(m, std::abs(a(i, j) - b(i, j)));
  return m;
}

Quat random_quat(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return normalized(Quat{n(rng), n(rng), n(rng), n(rng)});
}
}  // namespace

TEST(Quat, MatrixMatchesRotateAndRoundTrips) {
  std::mt19937 rng(7);
  for (int n = 0; n < 200; ++n) {
    const Quat q = random_quat(rng);
    const Mat3 r = to_matrix(q);
    const Vec3 v{0.3, -1.2, 2.5};
    EXPECT_LT(norm(r * v - rotate(q, v)), tol);
    EXPECT_LT(std::abs(determinant(r) - 1.0), tol);
    EXPECT_LT(max_abs_diff(r * transpose(r), Mat3::identity()), tol);
    const Quat back = Quat::from_matrix(r);
    // q and -q are the same rotation.
    const double sign = (back.w * q.w + back.x * q.x + back.y * q.y + back.z * q.z) < 0 ? -1 : 1;
    EXPECT_NEAR(back.w * sign, q.w, tol);
    EXPECT_NEAR(back.x * sign, q.x, tol);
    EXPECT_NEAR(back.y * sign, q.y, tol);
    EXPECT_NEAR(back.z * sign, q.z, tol);
  }
}

TEST(Quat, AxisAngleAboutZTurnsXIntoY) {
  const Quat q = Quat::from_axis_angle({0, 0, 1}, constants::pi / 2);
  const Vec3 r = rotate(q, {1, 0, 0});
  EXPECT_NEAR(r.x, 0.0, tol);
  EXPECT_NEAR(r.y, 1.0, tol);
  EXPECT_NEAR(r.z, 0.0, tol);
}

TEST(Quat, ProductComposesMatrices) {
  std::mt19937 rng(11);
  const Quat a = random_quat(rng), b = random_quat(rng);
  EXPECT_LT(max_abs_diff(to_matrix(a * b), to_matrix(a) * to_matrix(b)), tol);
}

TEST(Quat, NormalisationDriftIsRemoved) {
  // Integrating dq/dt = q (0, w)/2 with forward Euler grows |q| every step; renormalising must restore
  // a unit quaternion to round-off, and the rotation it represents must stay close to the exact one.
  const Vec3 omega{0.4, -0.7, 1.1};
  const double dt = 1e-3;
  Quat q = Quat::identity();
  Quat drifting = q;
  for (int n = 0; n < 10000; ++n) {
    drifting = drifting + quat_derivative(drifting, omega) * dt;
    q = normalized(q + quat_derivative(q, omega) * dt);
  }
  EXPECT_GT(std::abs(norm(drifting) - 1.0), 1e-4);  // the drift is real
  EXPECT_LT(std::abs(norm(q) - 1.0), 1e-15 * 10);
  // Forward Euler on a constant rate keeps the axis exactly; the angle error is O(dt): compare loosely.
  const Quat exact = Quat::from_rotation_vector(omega * 10.0);
  EXPECT_LT(max_abs_diff(to_matrix(q), to_matrix(exact)), 1e-2);
}

TEST(Euler321, RoundTripsOverTheWholeRange) {
  for (double yaw = -3.0; yaw <= 3.0; yaw += 0.7)
    for (double pitch = -1.5; pitch <= 1.5; pitch += 0.3)
      for (double roll = -3.0; roll <= 3.0; roll += 0.9) {
        const Euler321 e{yaw, pitch, roll};
        const Euler321 m = euler321_from_matrix(to_matrix(e));
        const Euler321 q = euler321_from_quat(to_quat(e));
        EXPECT_NEAR(m.yaw, yaw, tol);
        EXPECT_NEAR(m.pitch, pitch, tol);
        EXPECT_NEAR(m.roll, roll, tol);
        EXPECT_NEAR(q.yaw, yaw, 1e-12);
        EXPECT_NEAR(q.pitch, pitch, 1e-12);
        EXPECT_NEAR(q.roll, roll, 1e-12);
        EXPECT_LT(max_abs_diff(to_matrix(to_quat(e)), to_matrix(e)), tol);
      }
}

TEST(Euler321, RoundTripsWithinAMicroradianOfGimbalLock) {
  for (double sign : {-1.0, 1.0}) {
    const double pitch = sign * (constants::pi / 2 - 1e-6);
    const Euler321 e{0.8, pitch, -0.4};
    const Euler321 back = euler321_from_matrix(to_matrix(e));
    EXPECT_NEAR(back.pitch, pitch, 1e-15 * 100);
    // Yaw and roll come from entries of size cos(pitch) = 1e-6, so they carry ~1e-16/1e-6 = 1e-10 error.
    EXPECT_NEAR(back.yaw, 0.8, 1e-9);
    EXPECT_NEAR(back.roll, -0.4, 1e-9);
  }
}

TEST(Euler321, ExactGimbalLockGivesAnEquivalentRotation) {
  const Euler321 e{0.8, constants::pi / 2, -0.4};
  const Euler321 back = euler321_from_matrix(to_matrix(e));
  EXPECT_EQ(back.roll, 0.0);
  EXPECT_LT(max_abs_diff(to_matrix(back), to_matrix(e)), 1e-12);
}

TEST(RigidTransform, ComposeIsAssociativeAndInverseUndoes) {
  std::mt19937 rng(3);
  const RigidTransform a = RigidTransform::from(random_quat(rng), {1, 2, 3});
  const RigidTransform b = RigidTransform::from(random_quat(rng), {-0.5, 0.2, 4});
  const RigidTransform c = RigidTransform::from(random_quat(rng), {0, -3, 1});
  const RigidTransform l = (a * b) * c, r = a * (b * c);
  EXPECT_LT(max_abs_diff(l.R, r.R), tol);
  EXPECT_LT(norm(l.t - r.t), 10 * tol);
  const Vec3 x{0.7, -0.1, 2.2};
  EXPECT_LT(norm(inverse(a).apply(a.apply(x)) - x), 10 * tol);
  const RigidTransform id = a * inverse(a);
  EXPECT_LT(max_abs_diff(id.R, Mat3::identity()), tol);
  EXPECT_LT(norm(id.t), 10 * tol);
  // Child -> parent: (a * b) applies b first.
  EXPECT_LT(norm((a * b).apply(x) - a.apply(b.apply(x))), 10 * tol);
}

TEST(RigidTransform, RotationAboutAPointKeepsThePoint) {
  const Vec3 p{1, 2, 3};
  const RigidTransform t = RigidTransform::rotation_about(to_matrix(Euler321{0.3, 0.2, 0.1}), p);
  EXPECT_LT(norm(t.apply(p) - p), tol);
}

TEST(AngleUnwrapper, AccumulatesWholeTurns) {
  AngleUnwrapper unwrap;
  double last = 0;
  // Roll at 0.3 rad per sample for 5 turns, fed wrapped.
  for (int n = 0; n <= 105; ++n) {
    const double angle = 0.3 * n;
    last = unwrap(std::remainder(angle, 2 * constants::pi));
    EXPECT_NEAR(last, angle, 1e-12);
  }
  EXPECT_GT(last, 5 * 2 * constants::pi);
  // And backwards through zero.
  AngleUnwrapper back;
  for (int n = 0; n <= 50; ++n)
    EXPECT_NEAR(back(std::remainder(-0.5 * n, 2 * constants::pi)), -0.5 * n, 1e-12);
}
