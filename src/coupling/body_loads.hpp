#pragma once
// The loads of each body over the whole run (issue 8 item 3): the wall loads of every piece
// (flow/surface_loads.hpp), reduced over the ranks in a fixed order, then turned into body axes,
// coefficients (thesis eq. 55-56) and dimensional units (core/reference_scales.hpp).

#include <cstddef>
#include <span>
#include <vector>

#include "core/mat3.hpp"
#include "core/reference_scales.hpp"
#include "core/vec3.hpp"
#include "coupling/flow_block_set.hpp"
#include "coupling/flow_bodies.hpp"
#include "flow/surface_loads.hpp"

namespace freeflight::coupling {

// Collective (when the set has several ranks). Each piece's loads are summed from zero by its owner,
// merged over the ranks (parallel::merge_disjoint) and added in piece order, so every rank gets the same
// loads, and 1, 2 or 3 ranks agree bit for bit (the pieces do not depend on the rank count). Non-
// dimensional, frame C axes, moments about moment_points[body] (C coordinates; one per body).
// `pressure`: flow/surface_loads.hpp (wall_flux needs the pieces' face fluxes of the current state).
std::vector<flow::WallLoads> reduce_body_loads(const FlowBlockSet& set, std::size_t bodies, double p_ref,
                                               std::span<const Vec3> moment_points,
                                               flow::WallPressure pressure = flow::WallPressure::face_state);

// A force and a moment in one set of axes (and units).
struct ForceMoment {
  Vec3 force{};
  Vec3 moment{};
};

// From frame C axes to body axes: force_body = R^T force_C, likewise the moment, with R the body's
// attitude in C (v_C = R v_body; RigidTransform::R of its pose in C).
ForceMoment to_body_axes(const ForceMoment& c_axes, const Mat3& body_to_c);

// Coefficients of thesis eq. 55-56 in the non-dimensional units (rho_inf = a_inf = 1, so q = M^2 / 2):
// C_F = F / (q A_ref), C_M = M / (q A_ref L_ref), with M the reference Mach number the caller gives and
// A_ref, L_ref non-dimensional (FlowBodyConfig::reference_area, reference_length). Throws
// std::invalid_argument when q, A_ref or L_ref is not positive.
ForceMoment load_coefficients(const ForceMoment& loads, double mach_ref, double reference_area,
                              double reference_length);

// Non-dimensional loads in N and N m (LoadUnits::si) or lbf and ft lbf (imperial) by the reference scales
// (force() and moment()); a non-dimensional case (scales.dimensional false) keeps them as they are.
ForceMoment dimensional_loads(const ForceMoment& loads, const ReferenceScales& scales, LoadUnits units);

// The unit suffixes of the loads' column names: "N" and "N_m", "lbf" and "ft_lbf", or "" (non-dimensional).
const char* force_unit(const ReferenceScales& scales, LoadUnits units);
const char* moment_unit(const ReferenceScales& scales, LoadUnits units);

}  // namespace freeflight::coupling
