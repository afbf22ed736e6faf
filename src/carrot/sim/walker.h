#pragma once
// A walker executes footsteps: the embedded LIP simulator (sim/lip_walker.h) or the MuJoCo
// full body (body/mujoco_walker.h).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "carrot/lip/lip_model.h"

namespace carrot {

struct WalkerState {
  ComState com;                 // world frame
  double heading = 0.0;         // rad
  double turn_rate = 0.0;       // omega of the step in progress, rad/s
  Stance stance = Stance::kLeft;
  Eigen::Vector2d stance_foot = Eigen::Vector2d::Zero();
  double time_in_step = 0.0;    // s
  int steps = 0;                // touchdowns so far
  double time = 0.0;            // s since reset
};

// Joint trajectories of a full-body walker, sampled during an episode.
struct JointSample {
  double time = 0.0;              // s since reset
  std::vector<double> positions;  // rad, in the order of JointTrace::names
  std::vector<double> torques;    // N m
  std::vector<double> body_poses; // 7 per body of JointTrace::bodies: x y z (m), qw qx qy qz (world)
};
// One solid of a full-body walker, in its body's frame (MuJoCo's geom conventions: `size` holds
// half-sizes for boxes, radius and half-length for capsules and cylinders, radius for spheres).
struct BodyShape {
  int body = 0;                            // index into JointTrace::bodies
  std::string type;                        // box, sphere, capsule, cylinder or ellipsoid
  std::array<double, 3> size{};            // m
  std::array<double, 3> position{};        // in the body frame, m
  std::array<double, 4> quaternion{1, 0, 0, 0};  // w x y z, in the body frame
  std::array<double, 4> rgba{0.5, 0.5, 0.5, 1};
};
struct JointTrace {
  std::vector<std::string> names;
  std::vector<JointSample> samples;
  std::vector<std::string> bodies;  // the bodies whose poses JointSample::body_poses holds
  std::vector<BodyShape> shapes;    // how to draw them
};

class Walker {
 public:
  virtual ~Walker() = default;
  virtual std::string name() const = 0;
  virtual void Reset(const WalkerState& initial, uint64_t seed) = 0;
  virtual const WalkerState& state() const = 0;
  // Advances time by dt (within the current step).
  virtual void Advance(double dt) = 0;
  // Ends the step: the swing foot lands at `foot` and the next step turns at `turn_rate`.
  // Returns false when the walker cannot continue (a fall).
  virtual bool Touchdown(const Eigen::Vector2d& foot, double turn_rate) = 0;
  // The footstep planned for the end of the step in progress, after each re-solve: a full-body
  // walker steers its swing foot there. The LIP walker only needs Touchdown.
  virtual void Plan(const Eigen::Vector2d& /*footstep*/, double /*next_turn_rate*/) {}
  // True when the walker detects falls from its own body (full-body physics). A touchdown
  // without a feasible LMPC footstep is then not a fall: the walker walks the last feasible
  // plan on (SPEC 7's fall rule applies only once that plan has no footstep left). The LIP
  // walker has no body, so for it SPEC 7 holds as written.
  virtual bool falls_physically() const { return false; }
  // Joint trajectories are kept from the next Reset on while recording; nullptr when the walker
  // has no joints.
  virtual void set_recording(bool /*on*/) {}
  virtual const JointTrace* joint_trace() const { return nullptr; }
};

// Initial state at rest: CoM above the stance foot at `position`, facing `heading`.
WalkerState RestingState(const Eigen::Vector2d& position, double heading);

}  // namespace carrot
