#pragma once
// The MuJoCo walker's controller and model settings from a YAML file (`--walker-config FILE`):
// top-level keys named as the fields of MujocoWalkerParams (docs/mujoco.md lists them), each
// optional; a missing key keeps the value of `base`. H and T are not among them: the walker
// shares the LMPC's LIP (SPEC 4).
#include <string>

#include "carrot/body/mujoco_walker.h"
#include "carrot/core/status.h"

namespace carrot {

StatusOr<MujocoWalkerParams> LoadMujocoWalkerConfig(const std::string& path, const MujocoWalkerParams& base);
// Every key with its value in `params`, as a YAML file LoadMujocoWalkerConfig reads back.
std::string MujocoWalkerConfigYaml(const MujocoWalkerParams& params);

}  // namespace carrot
