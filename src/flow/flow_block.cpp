#include "flow/flow_block.hpp"

#include "flow/gas.hpp"

#include <stdexcept>
#include <string>

namespace freeflight::flow {

const RigidReference& kept_reference(FlowBlock& fb) {
  if (!fb.reference) {
    if (!(fb.pose.pose.R == Mat3::identity() && fb.pose.pose.t == Vec3{}))
      throw std::logic_error("block '" + fb.grid.name() +
                             "': it moved before its reference geometry was kept");
    fb.reference = rigid_reference(fb.vertices0, fb.metrics);
  }
  return *fb.reference;
}

void update_grid_speeds(FlowBlock& fb, const GridPose& p) {
  const bool rotates = p.omega.x != 0.0 || p.omega.y != 0.0 || p.omega.z != 0.0;
  const RigidReference* reference = rotates ? &kept_reference(fb) : nullptr;
  compute_grid_speeds(p, fb.metrics, reference, fb.gflux, fb.grid_velocity);
}

void initialise_block(FlowBlock& fb, const Vec5& w_init, double gamma) {
  const auto n = fb.grid.cells();
  const int g = grid::block_ghosts;
  fb.metrics = grid::compute_metrics(fb.grid);
  fb.vertices0 = fb.grid.vertices();
  for (int d = 0; d < 3; ++d) {
    const ArrayLayout fl = grid::face_layout(n, d);
    fb.gflux[d] = GhostedArray<double>(fl.n, g, 1, 0.0);
    fb.face_flux[d] = GhostedArray<double>(fl.n, g, 5, 0.0);
    fb.jac_faces[d] = ArrayLayout{fl.n, 0, 1};
    fb.jac_plus[d].assign(static_cast<std::size_t>(fb.jac_faces[d].total()), Block5f{});
    fb.jac_minus[d].assign(static_cast<std::size_t>(fb.jac_faces[d].total()), Block5f{});
  }
  fb.grid_velocity = GhostedArray<double>(n, g, 3, 0.0);
  const Vec5 q0 = to_conserved(w_init, gamma);
  fb.q = GhostedArray<double>(n, g, 5, 0.0);
  fb.w = GhostedArray<double>(n, g, 5, 0.0);
  for_each_index(fb.q.layout().with_ghosts(), [&](int i, int j, int k) {
    put5(fb.q, i, j, k, q0);
    put5(fb.w, i, j, k, w_init);
  });
  fb.q_n = fb.q;
  fb.q_nm1 = fb.q;
  fb.res = GhostedArray<double>(n, g, 5, 0.0);
  fb.rhs = GhostedArray<double>(n, g, 5, 0.0);
  fb.dq = GhostedArray<double>(n, g, 5, 0.0);
  fb.dt = GhostedArray<double>(n, g, 1, 1.0);
  fb.diag_cells = ArrayLayout{n, 0, 1};
  fb.diag.assign(static_cast<std::size_t>(fb.diag_cells.total()), Block5f{});
  fb.pose = pose_of(fb.motion, 0.0);  // the identity pose: the vertices are the reference ones
  fb.reference.reset();
  update_grid_speeds(fb, fb.pose);
}

void connect_ghost_vertices(std::vector<FlowBlock>& blocks, BlockHalos& vertex_halos) {
  if (vertex_halos.plan().kind != HaloKind::vertices)
    throw std::logic_error("connect_ghost_vertices: the plan is not a vertex plan");
  for (const FlowBlock& fb : blocks)
    if (!(fb.pose.pose.R == Mat3::identity() && fb.pose.pose.t == Vec3{}))
      throw std::logic_error("connect_ghost_vertices: a block has moved from its reference vertices");
  // Nothing to receive on this rank (no interfaces touch its blocks): the vertices, and so the metrics
  // initialise_block computed from them, stay as they are.
  if (vertex_halos.plan().local.empty() && vertex_halos.plan().peers.empty()) return;
  std::vector<ArrayView<double>> views;
  for (FlowBlock& fb : blocks) views.push_back(fb.grid.vertices().view());
  vertex_halos.exchange(views, halo_tag_vertices);
  for (FlowBlock& fb : blocks) {
    fb.metrics = grid::compute_metrics(fb.grid);
    fb.vertices0 = fb.grid.vertices();
    fb.reference.reset();
    update_grid_speeds(fb, fb.pose);
  }
}

}  // namespace freeflight::flow
