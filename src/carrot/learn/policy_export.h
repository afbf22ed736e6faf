#pragma once
// A policy for use outside carrot (`carrot export`, docs/python.md "Policy export"): the actor's
// deterministic action as a TorchScript module, and the contract a deployment must honour.
// LibTorch stays behind this header.
#include <filesystem>
#include <string>

#include "carrot/core/status.h"

namespace carrot::learn {

inline constexpr const char* kContractFormat = "carrot-policy-contract";
// 3: scalars [B, 19] (observation version 4); 2 took [B, 17] (version 3), 1 took [B, 14]
inline constexpr int kContractFormatVersion = 3;

// Writes (atomically) a TorchScript module whose forward(grid, scalars) maps raw observations to
// actions: grid [B, 64, 64] of 0/1 cells (any dtype), scalars [B, 19] raw SI values in the order
// of the contract -> [B, 2] float64 (d_c in m, phi_c in rad), the squashed mean as
// `carrot run --planner policy` takes it. The normalisation is inside the module.
// Returns the contract it embeds (extra file policy_contract.json) as JSON: versions,
// observation layout (grid geometry, scalar names, units and their normalisation), action
// bounds and scaling, and the policy's metadata.
StatusOr<std::string> ExportTorchScript(const std::filesystem::path& policy_file, const std::filesystem::path& out);

}  // namespace carrot::learn
