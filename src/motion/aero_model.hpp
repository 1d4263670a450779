#pragma once
// The aerodynamic-coefficient model of a store (issue 4 item 4, `[aero] model = "table"`): static
// coefficients tabulated in Mach number and total angle of attack in the aeroballistic (non-rolling) form,
// resolved into body axes by the aerodynamic roll angle, plus roll, pitch and yaw damping as functions of
// Mach. A pure function of the state: no memory, no allocation.
//
// Axes. Coefficients, rates and velocities here are in G&C body axes (x forward, y right, z down;
// core/frames.hpp), whatever the body's grid axes. With (u, v, w) the body's velocity relative to the air
// mass in those axes and V its magnitude:
//   total angle of attack  alpha_t = atan2(sqrt(v^2 + w^2), u)     in [0, pi]
//   aerodynamic roll angle phi_a   = atan2(v, w)                   (0: crossflow along +z, pure pitch)
//   angle of attack        alpha   = atan2(w, u),  sideslip beta = asin(v / V)
// The aeroballistic axes are the body axes rolled by phi_a about x, so that the crossflow lies along +z':
//   y' = (0, cos phi_a, -sin phi_a),   z' = (0, sin phi_a, cos phi_a)   (in body axes).
// The table gives, at (Mach, alpha_t), the force F = q S (-CA x + CY y' - CN z') and the moment about the
// moment reference point M = q S L (Cl x + Cm y' + Cn z'). So at phi_a = 0 (v = 0, alpha > 0) a positive CN
// pushes along -z (up) and Cm pitches nose up; at phi_a = 90 deg (w = 0, beta > 0) the same CN pushes along
// -y and Cm appears as a yaw moment -Cm about z. A body of revolution has CY = Cl = Cn = 0.
// Damping adds, in body axes, L/(2V) (Clp p, Cmq q, Cnr r) to the moment coefficients (p q r the body
// rates in G&C axes). Outside the table the coefficients are those of the nearest edge (clamped), never
// extrapolated.

#include <cstddef>
#include <vector>

#include "core/quat.hpp"
#include "core/vec3.hpp"
#include "motion/atmosphere.hpp"

namespace freeflight::motion {

// The six static coefficients of one table point, aeroballistic axes.
struct AeroCoefficients {
  double CA = 0.0, CN = 0.0, CY = 0.0, Cl = 0.0, Cm = 0.0, Cn = 0.0;
};

// Damping derivatives at one Mach number, per radian of non-dimensional rate p L/(2V) etc.
struct AeroDamping {
  double Clp = 0.0, Cmq = 0.0, Cnr = 0.0;
};

struct AeroTable {
  std::vector<double> mach;         // strictly increasing, at least one
  std::vector<double> alpha_total;  // rad, strictly increasing, at least one
  // coefficients[i * alpha_total.size() + j] at (mach[i], alpha_total[j]): Mach-major.
  std::vector<AeroCoefficients> coefficients;
  std::vector<double> damping_mach;  // strictly increasing; empty = no damping
  std::vector<AeroDamping> damping;  // one per damping_mach

  const AeroCoefficients& at(std::size_t i_mach, std::size_t j_alpha) const {
    return coefficients[i_mach * alpha_total.size() + j_alpha];
  }
};

// Throws std::invalid_argument naming the first inconsistency (sizes, empty or non-increasing breakpoints,
// non-finite values). The CSV reader (case/aero_table_csv.hpp) reports user errors with file and line
// before this is reached.
void validate(const AeroTable& table);

// Bilinear interpolation in (Mach, alpha_t), clamped to the table's edges in each direction separately.
AeroCoefficients interpolate(const AeroTable& table, double mach, double alpha_total);
// Linear interpolation in Mach, clamped; zeros when the table has no damping.
AeroDamping interpolate_damping(const AeroTable& table, double mach);

struct AeroReference {
  double area = 1.0;             // m^2, S
  double length = 1.0;           // m, L (also the length of the non-dimensional rates)
  Vec3 moment_reference_body{};  // m, in the body's grid axes (like the CG)
};

struct AeroInput {
  Quat attitude;                 // body (grid axes) -> inertial
  Vec3 cg_velocity_inertial{};   // m/s
  Vec3 omega_body{};             // rad/s, body grid axes, relative to the inertial frame
  Vec3 cg_body{};                // m, body grid axes
  Vec3 air_velocity_inertial{};  // m/s, the air mass's velocity in the inertial frame (the free stream)
  AtmosphereState air;
};

struct AeroLoads {
  Vec3 force_inertial{};                                          // N
  Vec3 moment_inertial{};                                         // N m, about the CG
  double mach = 0.0, alpha = 0.0, beta = 0.0, alpha_total = 0.0;  // rad
  double dynamic_pressure = 0.0;                                  // Pa
  // The same loads and air data in G&C body axes, for telemetry.
  Vec3 force_gandc{};         // N
  Vec3 moment_gandc{};        // N m, about the CG
  Vec3 air_velocity_gandc{};  // m/s, (u, v, w): the body's velocity relative to the air
  double airspeed = 0.0;      // m/s
  double aero_roll = 0.0;     // rad, phi_a
};

// Below this airspeed [m/s] the body is taken to be at rest in the air: no loads, angles zero.
inline constexpr double aero_min_airspeed = 1e-9;

AeroLoads aero_loads(const AeroTable& table, const AeroReference& ref, const AeroInput& in);

}  // namespace freeflight::motion
