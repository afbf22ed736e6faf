#pragma once
// NormalisedScalars (navigation_env.h) as one affine map per scalar, input = (raw - offset) / scale,
// for users who feed carrot's networks outside carrot (the exported policy and its contract).
#include <array>

#include "carrot/sim/navigation_env.h"

namespace carrot {

struct ScalarScaling {
  std::array<double, kScalarCount> offset{};
  std::array<double, kScalarCount> scale{};
};

// The map NormalisedScalars applies (tested to agree to float rounding).
const ScalarScaling& NetworkScalarScaling();

}  // namespace carrot
