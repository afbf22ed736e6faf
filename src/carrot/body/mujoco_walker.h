#pragma once
// The full-body walker: carrot's Digit-class biped (models/biped.xml, docs/mujoco.md) in MuJoCo,
// driven at 1 kHz by a task-space inverse-dynamics controller. The LMPC above it sees the CoM
// state measured from the model, so the LIP / full-body mismatch is real.
//
// Each millisecond the controller solves one equality-constrained least-squares problem over the
// joint accelerations and the contact wrenches of the feet on the ground (MuJoCo's mass matrix,
// bias forces and Jacobians): floating-base dynamics and zero stance-foot acceleration hold
// exactly; the CoM follows the LIP about the stance foot (ZMP at the sole's centre) at height H,
// the torso stays upright and turns at the commanded rate, and the swing foot tracks a smooth
// trajectory to the planned footstep. The joint torques follow from the actuated rows.
//
// MuJoCo's headers stay inside this module (pimpl).
#include <memory>
#include <string>
#include <vector>

#include "carrot/core/status.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/sim/walker.h"
#include "carrot/world/geometry.h"

namespace carrot {

struct MujocoWalkerParams {
  std::string model_path;            // MJCF file; empty = the embedded carrot biped (models/biped.xml)
  LipParams lip;                     // H = 1.0 m, T = 0.4 s (SPEC 4)
  DisturbanceParams disturbances;    // pushes: a velocity impulse applied as a force over push_duration
  double push_duration = 0.1;        // s
  // Model mismatch (`carrot evaluate --disturbances`): the simulated body differs from the model
  // the controller computes with. 1 and 0: none.
  double torso_mass_scale = 1.0;     // simulated torso mass and inertia over the model's
  double floor_friction = 0.0;       // sliding friction of the floor and both soles; 0: the model's
  double swing_height = 0.08;        // apex of the swing foot above the ground, m
  double landing_depth = 0.003;      // the swing reference ends this far below the ground, so the foot lands by contact, m
  double touchdown_phase = 0.5;      // a contact after this fraction of the step, within touchdown_distance of the
  double touchdown_distance = 0.05;  // footstep (m), is a touchdown: the foot then holds; a scuff farther away is not,
  double late_touchdown_phase = 0.9; // unless the step is this far through
  double fall_height = 0.6;          // fall when the torso frame drops below this height, m (standing: 1.1 m)
  double fall_tilt = 0.6;            // fall when the torso tilts beyond this angle from upright, rad (34 deg)
  double start_shift = 0.65;         // fraction of the way from the feet's midpoint to the left sole the CoM moves before walking
  double settle_time = 1.5;          // after reset, double support while the CoM moves above the left sole (not episode time), s
  double record_period = 0.01;       // joint samples while recording, s
  // Task gains (stiffness 1/s^2, damping 1/s) and weights of the least-squares problem.
  double com_height_kp = 400.0, com_height_kd = 40.0;
  double balance_kp = 60.0, balance_kd = 16.0;        // CoM over the feet while standing
  double torso_kp = 400.0, torso_kd = 40.0;
  double swing_kp = 1600.0, swing_kd = 80.0;
  double contact_kd = 20.0;                           // damps residual stance-foot velocity
  double com_weight = 100.0, torso_weight = 3.0, swing_weight = 3.0;
  double acceleration_weight = 1e-4;                  // regularises joint accelerations
  double force_weight = 1e-6, moment_weight = 1e-2;   // keeps contact wrenches small, CoP near the sole centre
  double yaw_moment_weight = 1e-3;                    // the feet's yaw moments (turning the torso)
  double load_weight = 1e-4;                          // double support: each foot's force toward its share of the weight
};

// Where a swing foot was planned to land and where it did.
struct Landing {
  int step = 0;
  Eigen::Vector2d planned = Eigen::Vector2d::Zero();
  Eigen::Vector2d actual = Eigen::Vector2d::Zero();
  double time = 0.0;  // s
};

// Figures of the loaded model (docs/mujoco.md's table is checked against these by the tests).
struct BodyFacts {
  double total_mass = 0.0;        // kg, the model's (what the controller computes with)
  double simulated_total_mass = 0.0;  // kg, the simulated body's (differs under a torso-mass mismatch)
  double straight_com_height = 0.0;    // m, legs straight, soles on the ground
  double straight_torso_height = 0.0;  // m, height of the torso frame (the hip axes) then
  double standing_knee = 0.0;          // rad, knee flexion of the initial pose (CoM at H)
  double standing_com_height = 0.0;    // m, in the initial pose
  double standing_torso_height = 0.0;  // m
  int joints = 0;                 // actuated joints
  std::vector<std::string> body_names;
  std::vector<double> body_masses;  // kg
};

class MujocoWalker final : public Walker {
 public:
  // Loads the model; the error names the file (or the embedded model) and MuJoCo's message.
  static StatusOr<std::unique_ptr<MujocoWalker>> Create(const MujocoWalkerParams& params = {});
  ~MujocoWalker() override;

  std::string name() const override { return "mujoco"; }
  bool falls_physically() const override { return true; }
  void Reset(const WalkerState& initial, uint64_t seed) override;
  const WalkerState& state() const override;
  void Advance(double dt) override;
  bool Touchdown(const Eigen::Vector2d& foot, double turn_rate) override;
  void Plan(const Eigen::Vector2d& footstep, double next_turn_rate) override;
  void set_recording(bool on) override;
  const JointTrace* joint_trace() const override;

  // Stands in double support for `seconds`, the CoM held above the feet (for tests and demos).
  void Stand(double seconds);
  bool fallen() const;
  const std::vector<Landing>& landings() const;
  BodyFacts facts() const;
  const MujocoWalkerParams& params() const;
  // Torso tilt from upright (rad) and height (m) now.
  double torso_tilt() const;
  double torso_height() const;
  // Pushes applied since reset.
  int pushes() const;
  // Physics steps taken since reset and the wall time they took, for real-time factors.
  long physics_steps() const;
  double physics_wall_s() const;

  // Offscreen rendering (OSMesa): frames of the episode as PNG files every `period` seconds of
  // simulated time, from a camera that follows the robot. Returns an error when no offscreen GL
  // context can be made on this machine.
  Status RecordFrames(const std::string& folder, double period, int width = 640, int height = 480);
  int frames_written() const;
  // Draws the scenario into the frames (decoration only; the physics has just the robot and the
  // floor): obstacles as 1 m high solids, the goal as a green disc of the goal tolerance's
  // radius. The planned footstep of the step in progress is always drawn, as an orange sole.
  void ShowInFrames(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& goal, double goal_radius);
  // One frame of the current state from the same camera, drawn with the same scenario
  // decorations, into memory (for Python's render()). The renderer is made on the first call.
  struct Frame {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;  // rows top-down
  };
  StatusOr<Frame> RenderFrame(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& goal, double goal_radius,
                              int width = 640, int height = 480);

 private:
  struct Impl;
  explicit MujocoWalker(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace carrot
