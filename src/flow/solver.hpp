#pragma once
// The residual, the implicit operator and the Newton / symmetric Gauss-Seidel update of one block
// (DESIGN.md "Flow solver"; thesis eq. 12-23).
//
// Newton sub-iteration m of step n -> n+1 solves
//   (c0 V / dt + dR/dQ) dQ = -G,   G = V / dt (c0 Q^m - c1 Q^n + c2 Q^{n-1}) + R(Q^m),
// backward Euler c = (1, 1, 0), BDF2 with the step ratio r = dt_n / dt_{n-1} (variable-step BDF2, exact
// for Q quadratic in time) c = ((1 + 2r)/(1 + r), 1 + r, r^2/(1 + r)), (3/2, 2, 1/2) at equal steps; steady
// runs are backward Euler with a local dt per cell from a CFL number. dR/dQ is the first-order Steger-Warming
// operator: the 7-point stencil of 5x5 blocks A+(W_L), A-(W_R) per face (stored in single precision:
// block5f.hpp), boundary neighbours (ghosts) held fixed (explicit conditions).
//
// Threads: residual, Jacobians and diagonal assembly are OpenMP loops over k-planes in which every value
// is computed by the same operations whatever the thread count; the sweeps use the threads with the
// wavefront and red_black orderings, whose results do not depend on the thread count either
// (flow/smoother.hpp). Results on 1 and 2 threads agree bit for bit (a test).

#include <array>

#include "core/enum_names.hpp"
#include "flow/flow_block.hpp"
#include "flow/schemes.hpp"
#include "flow/smoother.hpp"

namespace freeflight::flow {

struct Numerics {
  Scheme scheme = Scheme::roe;
  Limiter limiter = Limiter::van_albada;
  FluxParams flux;  // gamma, entropy fix
  Smoother smoother = Smoother::lexicographic;
  // Blocks one cell thick between two symmetry planes solved as two-dimensional (flow/planar.hpp); off:
  // every block three-dimensional, the path of the results before it existed.
  bool two_dimensional = true;
};

enum class Integrator { steady, backward_euler, bdf2 };
inline constexpr EnumName<Integrator> integrator_names[] = {{Integrator::steady, "steady"},
                                                            {Integrator::backward_euler, "backward_euler"},
                                                            {Integrator::bdf2, "bdf2"}};
constexpr std::span<const EnumName<Integrator>> enum_names(Integrator) { return integrator_names; }

// Time-derivative coefficients (c0, c1, c2) of the current step; step_ratio = dt of this step / dt of the
// previous one (used by BDF2 once a previous level exists).
struct TimeCoefficients {
  double c0 = 1.0, c1 = 1.0, c2 = 0.0;
};
TimeCoefficients time_coefficients(Integrator integ, bool have_previous_level, double step_ratio);

// Primitive states of the interior cells from Q.
void compute_primitives(FlowBlock& fb, double gamma);
// Ghost layers from every physical boundary region of the block; interface ghosts come from the halo
// exchange (step_phases.hpp fill_ghosts).
void apply_boundaries(FlowBlock& fb, const Vec5& freestream, double gamma);
// res = sum of outgoing numerical fluxes per interior cell (MUSCL + Roe or Steger-Warming). Needs W with
// ghosts. Cells that are not active (iblank) get zero.
void compute_residual(FlowBlock& fb, const Numerics& num);
// compute_residual in parts, so that the halo messages travel while the inner faces are computed: the
// numerical fluxes of a band of faces (interior: per direction d the faces 2 .. n_d - 2 along d, whose
// stencil reads interior cells only; near_ghosts: the others), then the sum into res. Every face is
// computed by the same operations in any band: the parts give compute_residual's result bit for bit.
enum class FaceBand { all, interior, near_ghosts };
void compute_face_fluxes(FlowBlock& fb, const Numerics& num, FaceBand band);
void sum_face_fluxes(FlowBlock& fb);
// The numerical fluxes of the tangent-wall faces alone (those a direction of fb.span carries), by the same
// operations as compute_face_fluxes: what the wall-flux loads read (surface_loads.hpp), bit for bit as after
// compute_residual, at a small part of its cost. Needs W with ghosts; the other faces keep what they had.
void compute_wall_face_fluxes(FlowBlock& fb, const Numerics& num);
// dt per cell: cfl * V / sum_d (|U| + a) |S|_d (steady), or the global dt everywhere (cfl <= 0).
void compute_time_steps(FlowBlock& fb, double gamma, double cfl, double dt_global);
// rhs = -G for the current coefficients; returns nothing. Needs res and dt.
void compute_rhs(FlowBlock& fb, const TimeCoefficients& tc, bool unsteady);
// Face Jacobians A+-, then the inverses of the diagonal blocks c0 V/dt I + sum A+ - sum A-, with the
// linearised dependence of symmetry and extrapolation ghosts on their interior cell (boundary.hpp
// ghost_jacobian) folded in.
// `pseudo_cfl` > 0 (an unsteady step's dual time stepping, StepControls::pseudo_cfl) adds V / dtau to each
// diagonal block, dtau = pseudo_cfl V / (sum of the faces' spectral radii), as a steady step's local time.
void assemble_implicit(FlowBlock& fb, double gamma, double c0, double pseudo_cfl = 0.0);

// Q += dQ on interior active cells. Returns the first bad cell (non-finite, rho <= 0 or p <= 0) in
// lexicographic order, or found = false.
struct BadCell {
  bool found = false;
  std::array<int, 3> cell{0, 0, 0};
  int equation = 0;  // the conserved equation (0 mass, 1-3 momentum, 4 energy) or 5 for pressure
  double value = 0.0;
};
// With `update_limit` f > 0 a cell's dQ is first scaled by the largest alpha in {1, 1/2, 1/4, ...}
// (down to 2^-10, else 0) that keeps its density and pressure above (1 - f) times their values
// (Numerics::update_limit); `limited` (if given) counts the cells scaled.
BadCell apply_update(FlowBlock& fb, double gamma, double update_limit = 0.0, long* limited = nullptr);

// Sums over interior active cells of (res / V)^2 per equation, summed plane by plane in a fixed order, and
// the number of cells counted.
struct ResidualSums {
  std::array<double, 5> sum_sq{0, 0, 0, 0, 0};
  std::int64_t cells = 0;
};
ResidualSums residual_sums(const FlowBlock& fb);

}  // namespace freeflight::flow
