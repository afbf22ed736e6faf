#include "carrot/learn/policy_export.h"

#include <torch/script.h>

#include <nlohmann/json.hpp>
#include <cstdio>
#include <sstream>

#include "carrot/core/atomic_file.h"
#include "carrot/core/version.h"
#include "carrot/learn/policy_impl.h"
#include "carrot/sim/scalar_scaling.h"

namespace carrot::learn {
namespace {

const std::array<const char*, kScalarCount> kScalarUnits = {"m",   "m", "m/s", "m/s", "rad", "-1 left stance, +1 right", "m",
                                                            "rad", "m", "m",   "m",   "rad/s", "m", "rad",
                                                            "steps", "m", "steps", "m", "rad"};

std::string AttributeName(const std::string& parameter) {
  std::string name = parameter;
  std::replace(name.begin(), name.end(), '.', '_');
  return name;
}

// The actor's deterministic path, written out with the parameters as attributes.
std::string ForwardSource(const NetworkConfig& c, const RewardParams& bounds) {
  std::ostringstream s;
  s.precision(17);
  auto conv = [&](int layer, int stride) {
    s << "    x = torch.relu(torch.max_pool2d(torch.conv2d(x, self.encoder_conv" << layer << "_weight, self.encoder_conv"
      << layer << "_bias, [" << stride << ", " << stride << "], [1, 1]), [2, 2]))\n";
  };
  auto fc = [&](const std::string& layer, bool relu) {
    s << "    x = " << (relu ? "torch.relu(" : "") << "torch.addmm(self." << layer << "_bias, x, self." << layer
      << "_weight.t())" << (relu ? ")" : "") << "\n";
  };
  s << "def forward(self, grid: Tensor, scalars: Tensor) -> Tensor:\n"
    << "    x = grid.float().reshape(-1, 1, " << kGridSide << ", " << kGridSide << ")\n"
    << "    s = ((scalars.double() - self.scalar_offset) / self.scalar_scale).float()\n"
    << "    s = s.narrow(1, 0, " << c.scalar_inputs << ")\n";
  conv(1, c.first_stride);
  conv(2, 1);
  conv(3, 1);
  s << "    x = x.flatten(1)\n";
  fc("encoder_fc1", true);
  fc("encoder_fc2", true);
  s << "    x = torch.cat([x, s], 1)\n";
  fc("head_fc1", true);
  fc("head_fc2", true);
  fc("head_fc3", true);
  fc("head_fc4", false);
  s << "    a = torch.tanh(x.narrow(1, 0, 2)).double()\n"
    << "    return torch.stack([0.5 * (a[:, 0] + 1.0) * " << bounds.max_subgoal_distance << ", a[:, 1] * "
    << bounds.max_subgoal_direction << "], 1)\n";
  return s.str();
}

nlohmann::json Contract(const Policy& policy, const std::filesystem::path& policy_file) {
  const auto& impl = policy.impl();
  const ScalarScaling& scaling = NetworkScalarScaling();
  const OccupancyGridParams grid;
  const RewardParams bounds;
  nlohmann::json scalars = nlohmann::json::array();
  for (int i = 0; i < kScalarCount; ++i)
    scalars.push_back(nlohmann::json{{"index", i},
                                     {"name", ScalarNames()[i]},
                                     {"unit", kScalarUnits[i]},
                                     {"offset", scaling.offset[i]},
                                     {"scale", scaling.scale[i]},
                                     {"read_by_network", i < impl.config.scalar_inputs}});
  nlohmann::json j;
  j["format"] = kContractFormat;
  j["format_version"] = kContractFormatVersion;
  j["carrot_version"] = kVersion;
  j["policy_file"] = policy_file.filename().string();
  j["policy_format_version"] = kPolicyFormatVersion;
  j["observation_version"] = ObservationVersion(impl.config.scalar_inputs);
  j["network"] = nlohmann::json::parse(impl.config.ToJson());
  j["metadata"] = impl.metadata.empty() ? nlohmann::json::object() : nlohmann::json::parse(impl.metadata);
  j["inputs"] = {
      {"grid",
       {{"shape", {"B", kGridSide, kGridSide}},
        {"values", "1 where the cell overlaps an obstacle, else 0"},
        {"frame", "robot-centric, heading-aligned: row 0 is farthest ahead, row 63 farthest behind; column 0 is leftmost, column 63 rightmost"},
        {"ahead_m", grid.ahead},
        {"behind_m", grid.behind},
        {"side_m", grid.side},
        {"cell_m", GridCellSize(grid)}}},
      {"scalars",
       {{"shape", {"B", kScalarCount}},
        {"values", "raw SI values, world frame; the module normalises them as (raw - offset) / scale"},
        {"entries", scalars}}}};
  j["output"] = {{"shape", {"B", 2}},
                 {"dtype", "float64"},
                 {"names", {"d_c", "phi_c"}},
                 {"units", {"m", "rad"}},
                 {"bounds", {{0.0, bounds.max_subgoal_distance}, {-bounds.max_subgoal_direction, bounds.max_subgoal_direction}}},
                 {"mapping", "u = tanh(mean); d_c = (u_0 + 1) / 2 * d_max, phi_c = u_1 * phi_max (the deterministic action)"},
                 {"use", "c = p + d_c [cos(theta + phi_c), sin(theta + phi_c)], omega_k = phi_c / (N T) (SPEC 1)"}};
  if (policy.guided()) {
    j["output"]["guided"] =
        "observation version 4: the output corrects the guide's action (scalars d_c_guide, phi_c_guide; the RRT-LMPC "
        "expert with the view network.guide_view, docs/mdp.md): walk (d_c_guide + F (d_c - d_max / 2), phi_c_guide + F phi_c), "
        "clipped to the bounds, as above, with F = network.guide_correction";
  }
  return j;
}

}  // namespace

StatusOr<std::string> ExportTorchScript(const std::filesystem::path& policy_file, const std::filesystem::path& out) {
  auto policy = Policy::Load(policy_file);
  if (!policy.ok()) return policy.status();
  const auto& impl = policy.value()->impl();
  try {
    torch::jit::Module module("CarrotPolicy");
    for (const auto& p : impl.actor->named_parameters())
      module.register_parameter(AttributeName(p.key()), p.value().detach().clone(), false);
    const ScalarScaling& scaling = NetworkScalarScaling();
    module.register_buffer("scalar_offset", torch::tensor(std::vector<double>(scaling.offset.begin(), scaling.offset.end()),
                                                          torch::kFloat64));
    module.register_buffer("scalar_scale", torch::tensor(std::vector<double>(scaling.scale.begin(), scaling.scale.end()),
                                                         torch::kFloat64));
    module.define(ForwardSource(impl.config, RewardParams{}));
    module.eval();
    std::ostringstream bytes;
    const std::string contract = Contract(*policy.value(), policy_file).dump(2);
    module.save(bytes, {{"policy_contract.json", contract}});
    const Status written = WriteFileAtomically(out, bytes.str());
    if (!written.ok()) return written;
    return contract;
  } catch (const std::exception& e) {
    // LibTorch's messages span lines (the first may be empty): keep the first line with text.
    std::istringstream lines(e.what());
    std::string line, first;
    while (first.empty() && std::getline(lines, line)) first = line;
    return Status::Error(out.string() + ": cannot export the policy (" + first + ")");
  }
}

}  // namespace carrot::learn
