#pragma once
// Finds carrot's own data (the committed policies) from any working directory.
#include <filesystem>

namespace carrot {

// `relative` (a path inside the repository, such as policies/sac-demo/policy.pt) as found, in
// this order: from the working directory; from the binary's repository (build/src/carrot ->
// ../../); from an installed share folder (bin/carrot -> ../share/carrot/); from the source tree
// the binary was built from. When none holds it, `relative` itself (so errors name it).
std::filesystem::path FindDataPath(const std::filesystem::path& relative);

}  // namespace carrot
