#pragma once
// The full-body walker's solids and their world poses, for traces and 3-D viewers. Internal to
// the body module (it takes MuJoCo's types).
#include <mujoco/mujoco.h>

#include "carrot/sim/walker.h"

namespace carrot {

// Fills trace->bodies and trace->shapes from the robot's bodies (every body but the world) and
// the solids attached to them.
void DescribeBodies(const mjModel* model, JointTrace* trace);
// Appends the world pose of every body DescribeBodies listed (7 numbers each) to `poses`.
void AppendBodyPoses(const mjModel* model, const mjData* data, std::vector<double>* poses);

}  // namespace carrot
