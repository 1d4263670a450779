#include "coupling/frame_motion.hpp"

namespace freeflight::coupling {

FrameState frame_state(const FrameConfig& frame, const std::vector<FlowBodyConfig>& bodies, double t) {
  FrameState fs;
  fs.time = t;
  for (const FlowBodyConfig& b : bodies) fs.inertial.push_back(motion::evaluate(b.motion, t));
  if (frame.follow_body >= 0) {
    // Pinned: the followed point stays where it was at t = 0, so X_C is its displacement since then.
    const FlowBodyConfig& b = bodies[std::size_t(frame.follow_body)];
    const motion::BodyKinematics& k = fs.inertial[std::size_t(frame.follow_body)];
    const Vec3 now = k.pose.apply(b.reference_point);
    const Vec3 start = motion::evaluate(b.motion, 0.0).pose.apply(b.reference_point);
    fs.offset = now - start;
    fs.velocity = k.velocity_at(now);
  } else {
    fs.velocity = frame.velocity;
    fs.offset = t * frame.velocity;
  }
  set_poses_in_c(fs);
  return fs;
}

void set_poses_in_c(FrameState& fs) {
  const RigidTransform to_c = RigidTransform::translation(-fs.offset);
  fs.in_c.clear();
  for (const motion::BodyKinematics& k : fs.inertial) {
    motion::BodyKinematics c;
    c.pose = to_c * k.pose;
    c.velocity = k.velocity - fs.velocity;
    c.omega = k.omega;
    fs.in_c.push_back(c);
  }
}

std::vector<int> body_of_blocks(const std::vector<FlowBodyConfig>& bodies, std::size_t deck_blocks) {
  std::vector<int> of(deck_blocks, -1);
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (const int blk : bodies[b].blocks) of[std::size_t(blk)] = int(b);
  return of;
}

std::vector<flow::GridPose> grid_poses(const FlowBlockSet& set, const std::vector<int>& block_body,
                                       const FrameState& fs) {
  std::vector<flow::GridPose> poses;
  poses.reserve(set.local.size());
  for (const std::size_t p : set.distribution.local) {
    const int body = block_body[std::size_t(set.pieces[p].parent)];
    flow::GridPose g;
    if (body < 0) {
      g.velocity = fs.velocity;  // fixed in C: the frame's own velocity
    } else {
      const motion::BodyKinematics& c = fs.in_c[std::size_t(body)];
      g.pose = c.pose;
      g.velocity = c.velocity + fs.velocity;  // inertial velocity of the grid's origin
      g.omega = c.omega;
    }
    poses.push_back(g);
  }
  return poses;
}

}  // namespace freeflight::coupling
