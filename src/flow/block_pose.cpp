#include "flow/block_pose.hpp"

namespace freeflight::flow {

void set_grid_pose(FlowBlock& fb, const GridPose& p) {
  const bool moved = !(p.pose.R == fb.pose.pose.R && p.pose.t == fb.pose.pose.t);
  if (moved) {
    place_vertices(p.pose, fb.vertices0, fb.grid.vertices());
    grid::update_metrics(fb.grid, fb.metrics);
  }
  const bool speeds = moved || !(p.velocity == fb.pose.velocity) || !(p.omega == fb.pose.omega);
  if (speeds) {
    compute_grid_speeds(p, fb.grid.vertices(), fb.metrics, fb.gflux, fb.grid_velocity);
    fb.span = Span::three_d;  // the planes may have moved: three-dimensional until refresh_spans looks again
    fb.span_looked_with.reset();
  }
  fb.pose = p;
}

}  // namespace freeflight::flow
