#pragma once
// Pressure loads on the walls of one block (issue 8 item 3; thesis eq. 55-56), non-dimensional and in
// frame C axes. Every face of a tangent-wall region tagged with a body (BoundaryRegion::body >= 0) whose
// cell solves (iblank active: an overset hole or receiver's face counts in no body, DESIGN.md "Overset
// assembly") carries a constant pressure, the wall state of flow/wall_faces.hpp, and adds to its body
//   dF = -(p_wall - p_ref) S,    dM = -(p_wall - p_ref) (integral of x x n dA - point x S),
// with S the face's area vector into the fluid (out of the body) and the first moment integrated exactly
// over the bilinear face (flow/grid_motion.hpp face_moment), so that a uniform pressure on a closed
// wall gives zero force and zero moment to round-off, and moving the moment point obeys
// M_b = M_a + (a - b) x F exactly in exact arithmetic.
//
// Which pressure a face carries (WallPressure):
//  - face_state: the wall state's pressure (flow/wall_faces.hpp), the one the surface output shows. It is
//    the wall cell's own pressure, first-order accurate at the wall where the pressure has a normal
//    gradient (a curved wall): the d'Alembert check on a cylinder gives a drag that changes sign with the
//    grid (verification/loads);
//  - wall_flux: the momentum in the solver's numerical flux through the wall face (fb.face_flux, from the
//    last residual evaluation: call it after compute_residual on the current state): its normal part
//    p = F_momentum . S / |S|^2 as the face's pressure, its small tangential part (the limiter acts on
//    Cartesian components, so the reconstructed states either side are not exact mirror images on an
//    oblique wall) as a force at the face centroid. This is the force the discrete momentum balance
//    feels, the far field's momentum deficit: its drag on the cylinder converges at second order.
//
// p_ref is normally the free-stream static pressure, 1/gamma in the flow's units (flow/gas.hpp): the
// loads are then those of the pressure minus the free stream's, which is what a body whose walls do not
// all lie in the grid (a sting, a symmetry plane) feels.

#include <span>

#include "core/enum_names.hpp"
#include "core/vec3.hpp"
#include "flow/flow_block.hpp"

namespace freeflight::flow {

enum class WallPressure { face_state, wall_flux };

inline constexpr EnumName<WallPressure> wall_pressure_names[] = {{WallPressure::face_state, "face_state"},
                                                                 {WallPressure::wall_flux, "wall_flux"}};
constexpr std::span<const EnumName<WallPressure>> enum_names(WallPressure) { return wall_pressure_names; }

struct WallLoads {
  Vec3 force{};       // non-dimensional (units of p* L_ref^2), frame C axes
  Vec3 moment{};      // about the body's moment point, frame C axes
  double area = 0.0;  // wetted area of the body's wall faces (L_ref^2)

  WallLoads& operator+=(const WallLoads& o) {
    force += o.force;
    moment += o.moment;
    area += o.area;
    return *this;
  }
};

// Adds this block's wall loads to per_body[body] for every wall region with body >= 0, moments about
// moment_points[body] (C coordinates). The ghost primitives must be filled (boundary conditions
// applied). Throws std::invalid_argument when the spans differ in size or a region's body is not below
// per_body.size().
void accumulate_wall_loads(const FlowBlock& fb, double p_ref, std::span<const Vec3> moment_points,
                           std::span<WallLoads> per_body, WallPressure pressure = WallPressure::face_state);

}  // namespace freeflight::flow
