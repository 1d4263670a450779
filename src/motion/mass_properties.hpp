#pragma once
// Mass and inertia of a rigid body (DESIGN.md "(6+)DOF"): the inertia tensor is about the body's CG, in axes
// parallel to the body's grid axes, and includes the products of inertia.
//
// Sign convention of the products (the usual one, and Beggar's `ixy ixz iyz`): Ixy = integral of x y dm, so
// the tensor is
//     [  Ixx  -Ixy  -Ixz ]
//     [ -Ixy   Iyy  -Iyz ]
//     [ -Ixz  -Iyz   Izz ]

#include <array>

#include "core/mat3.hpp"

namespace freeflight::motion {

struct MassProperties {
  double mass = 0.0;                // kg
  Mat3 inertia = Mat3::identity();  // kg m^2, about the CG, body axes
};

// The tensor from moments and products of inertia (convention above).
constexpr Mat3 inertia_tensor(double ixx, double iyy, double izz, double ixy, double ixz, double iyz) {
  return Mat3{{{ixx, -ixy, -ixz}, {-ixy, iyy, -iyz}, {-ixz, -iyz, izz}}};
}

// Eigenvalues of a symmetric matrix, ascending (closed-form trigonometric solution of the cubic).
std::array<double, 3> symmetric_eigenvalues(const Mat3& m);

// Validation helpers for input checking (case/ calls them; they never throw).
bool is_symmetric(const Mat3& m, double relative_tolerance = 1e-12);
// All eigenvalues positive: a rigid body with volume has a positive definite inertia tensor.
bool is_positive_definite(const Mat3& m);
// Each principal moment is at most the sum of the other two (Ia <= Ib + Ic): the condition for a real mass
// distribution, since J = tr(S) 1 - S with the second-moment matrix S = integral of r r^T dm >= 0. Allows a
// relative slack of `relative_tolerance` for rounded inputs (a thin disc has I1 = I2 + I3 exactly).
bool satisfies_triangle_inequality(const Mat3& m, double relative_tolerance = 1e-9);

}  // namespace freeflight::motion
